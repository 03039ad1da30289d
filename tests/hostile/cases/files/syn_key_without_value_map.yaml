extends: grid.yaml
learning:
  alpha
  gamma: 0.9
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: .*YAML syntax
