world: grid.yaml
vary:
  a: {key: learning.alhpa, values: [1]}
seeds: [1]
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}:3:\d+: .*alhpa
