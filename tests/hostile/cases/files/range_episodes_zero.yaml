extends: grid.yaml
training: {episodes: 0}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: training\.episodes: 
