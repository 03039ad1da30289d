extends: grid.yaml
lëarning: {alpha: 0.2}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: lëarning: unknown key
