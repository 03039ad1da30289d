world: grid.yaml
seeds: [-1]
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}:2:\d+: seeds
