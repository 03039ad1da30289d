extends: grid.yaml
experiment: {max_steps: -1}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: experiment\.max_steps: 
