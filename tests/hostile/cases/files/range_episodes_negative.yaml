extends: grid.yaml
training: {episodes: -5}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: training\.episodes: 
