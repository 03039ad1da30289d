extends: grid.yaml
learning: {algo: 7}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.algo: 
