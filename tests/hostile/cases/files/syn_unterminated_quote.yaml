extends: grid.yaml
name: "abc
seed: 1
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: .*YAML syntax
