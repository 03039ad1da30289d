extends: grid.yaml
training: {episodes: true}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: training\.episodes: 
