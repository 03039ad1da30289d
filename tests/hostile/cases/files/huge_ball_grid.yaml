extends: bf.yaml
experiment: {grid: {cols: 100000, rows: 100000}}
# cmd: train {file} --quiet --out out
# exit: 2
# where: {file}:2:\d+: experiment\.grid
