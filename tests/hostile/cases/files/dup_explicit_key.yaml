extends: grid.yaml
? seed
: 1
? seed
: 2
# cmd: validate {file}
# exit: 2
# where: {file}:4:\d+: seed: duplicate key
