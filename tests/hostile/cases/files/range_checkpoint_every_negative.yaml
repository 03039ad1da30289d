extends: grid.yaml
training: {checkpoint_every: -1}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: training\.checkpoint_every: 
