extends: bf.yaml
experiment: {grid: {cols: 4294967296, rows: 2}}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: experiment\.grid\.cols: 
