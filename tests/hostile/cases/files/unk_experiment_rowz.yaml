extends: grid.yaml
experiment:
  rowz: 4
# cmd: validate {file}
# exit: 2
# where: {file}:3:\d+: experiment\.rowz: unknown key
