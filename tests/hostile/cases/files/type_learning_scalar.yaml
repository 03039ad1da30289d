extends: grid.yaml
learning: 5
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning: 
