extends: grid.yaml
training: [1]
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: training: 
