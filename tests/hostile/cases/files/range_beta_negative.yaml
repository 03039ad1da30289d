extends: grid.yaml
learning: {beta: -1}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.beta: 
