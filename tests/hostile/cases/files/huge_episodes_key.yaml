extends: grid.yaml
training: {episodes: 1e12}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: training\.episodes: 
