extends: bf.yaml
ball: {radiuss: 0.02}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: ball\.radiuss: unknown key
