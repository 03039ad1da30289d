extends: grid.yaml
base: &b {alpha: 0.5}
learning:
  <<: *b
  alpha: 0.6
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: 
