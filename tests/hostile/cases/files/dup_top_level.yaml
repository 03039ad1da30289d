extends: grid.yaml
training: {episodes: 2}
training: {episodes: 3}
# cmd: validate {file}
# exit: 2
# where: {file}:3:\d+: training: duplicate key
