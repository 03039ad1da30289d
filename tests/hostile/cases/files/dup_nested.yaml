extends: grid.yaml
learning:
  alpha: 0.5
  alpha: 0.6
# cmd: validate {file}
# exit: 2
# where: {file}:4:\d+: learning\.alpha: duplicate key
