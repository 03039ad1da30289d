extends: bf.yaml
physics: {dt: 0}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: physics\.dt: 
