extends: grid.yaml
lerning: {alpha: 0.2}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: lerning: unknown key
