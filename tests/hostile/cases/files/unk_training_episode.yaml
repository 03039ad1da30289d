extends: grid.yaml
training:
  episode: 5
# cmd: validate {file}
# exit: 2
# where: {file}:3:\d+: training\.episode: unknown key
