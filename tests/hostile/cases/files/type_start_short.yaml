extends: grid.yaml
experiment: {start: [3]}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: experiment\.start
