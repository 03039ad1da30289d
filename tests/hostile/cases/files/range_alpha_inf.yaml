extends: grid.yaml
learning: {alpha: .inf}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.alpha: 
