extends: grid.yaml
experiment:
  rows: 4
  cols: 12
  rows: 5
# cmd: validate {file}
# exit: 2
# where: {file}:5:\d+: experiment\.rows: duplicate key
