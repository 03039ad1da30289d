extends: grid.yaml
name: [a]
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: name: 
