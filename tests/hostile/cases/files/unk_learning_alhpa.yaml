extends: grid.yaml
learning: {alhpa: 0.2}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.alhpa: unknown key
