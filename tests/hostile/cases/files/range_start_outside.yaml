extends: grid.yaml
experiment: {start: [9, 0]}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: experiment\.start
