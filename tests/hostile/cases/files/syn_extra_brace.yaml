extends: grid.yaml
learning: {alpha: 0.5}}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: .*YAML syntax
