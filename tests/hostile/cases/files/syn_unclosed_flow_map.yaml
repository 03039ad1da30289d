extends: grid.yaml
learning: {alpha: 0.2
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: .*YAML syntax
