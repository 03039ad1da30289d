extends: grid.yaml
"": 1
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: .*unknown key
