extends: grid.yaml
learning: {gamma: 1.5}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.gamma: 
