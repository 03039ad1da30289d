extends: bf.yaml
referee:
  offside: true
# cmd: validate {file}
# exit: 2
# where: {file}:3:\d+: referee\.offside: unknown key
