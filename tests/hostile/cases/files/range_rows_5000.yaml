extends: grid.yaml
experiment: {rows: 5000}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: experiment\.rows: 
