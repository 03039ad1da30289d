extends: grid.yaml
extends: grid.yaml
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: extends: duplicate key
