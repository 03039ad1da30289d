extends: grid.yaml
experiment:
  wind: [0, 1
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: .*YAML syntax
