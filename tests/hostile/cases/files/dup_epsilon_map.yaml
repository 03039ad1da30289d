extends: grid.yaml
learning:
  epsilon: {start: 0.2, start: 0.3}
# cmd: validate {file}
# exit: 2
# where: {file}:3:\d+: learning\.epsilon\.start: duplicate key
