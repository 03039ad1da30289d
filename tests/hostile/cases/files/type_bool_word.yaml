extends: grid.yaml
experiment: {cliff_returns_to_start: maybe}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: experiment\.cliff_returns_to_start: 
