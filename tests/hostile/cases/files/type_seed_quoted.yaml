extends: grid.yaml
seed: '2'
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: seed: 
