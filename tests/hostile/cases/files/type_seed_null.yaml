extends: grid.yaml
seed: ~
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: seed: 
