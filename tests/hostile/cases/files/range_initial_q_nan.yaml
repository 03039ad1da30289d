extends: grid.yaml
learning: {initial_q: .nan}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.initial_q: 
