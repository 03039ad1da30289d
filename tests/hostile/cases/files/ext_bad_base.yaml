extends: base.yaml
seed: 3
# cmd: validate {file}
# exit: 2
# where: base\.yaml:2:\d+: learning\.alhpa: unknown key
#== file base.yaml
extends: grid.yaml
learning: {alhpa: 1}
