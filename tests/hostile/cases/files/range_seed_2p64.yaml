extends: grid.yaml
seed: 18446744073709551616
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: seed: 
