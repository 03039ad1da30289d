extends: grid.yaml
learning: {epsilon: -0.1}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.epsilon: 
