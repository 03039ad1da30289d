extends: grid.yaml
learning:
  epsilon: {start: 0.2, stat: 0.1}
# cmd: validate {file}
# exit: 2
# where: {file}:3:\d+: learning\.epsilon\.stat: unknown key
