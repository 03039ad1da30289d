extends: grid.yaml
name: *nope
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: .*(alias|YAML syntax)
