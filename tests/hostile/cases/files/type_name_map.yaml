extends: grid.yaml
name: {a: 1}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: name: 
