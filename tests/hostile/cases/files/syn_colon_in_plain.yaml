extends: grid.yaml
name: a: b
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: .*YAML syntax
