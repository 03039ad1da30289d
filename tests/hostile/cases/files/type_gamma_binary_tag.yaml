extends: grid.yaml
learning: {gamma: !!binary aGVsbG8=}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.gamma: 
