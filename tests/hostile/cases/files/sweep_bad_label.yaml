world: grid.yaml
vary:
  a:
    values: {'x/../y': {learning.alpha: 0.5}}
seeds: [1]
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}:4:\d+: vary\.a
