extends: grid.yaml
seed: 1e30
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: seed: 
