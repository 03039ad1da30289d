extends: grid.yaml
learning: &l {alpha: 0.5}
training: *l
# cmd: validate {file}
# exit: 2
# where: {file}:(2|3):\d+: training\.alpha: unknown key
