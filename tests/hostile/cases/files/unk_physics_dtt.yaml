extends: grid.yaml
physics: {dtt: 0.01}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: physics\.dtt: unknown key
