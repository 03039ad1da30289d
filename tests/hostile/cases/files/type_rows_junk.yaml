extends: grid.yaml
experiment: {rows: 4x}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: experiment\.rows: 
