extends: grid.yaml
...
name: b
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: 
