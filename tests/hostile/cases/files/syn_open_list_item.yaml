extends: grid.yaml
experiment:
  cliff:
    - {row: 3, cols: [1, 10]
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: .*YAML syntax
