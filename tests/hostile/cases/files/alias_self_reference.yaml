extends: grid.yaml
a: &a [*a]
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: 
