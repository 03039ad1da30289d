extends: grid.yaml
learning: {epsilon: -.inf}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.epsilon: 
