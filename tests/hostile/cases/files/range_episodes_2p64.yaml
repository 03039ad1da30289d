extends: grid.yaml
training: {episodes: 18446744073709551617}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: training\.episodes: 
