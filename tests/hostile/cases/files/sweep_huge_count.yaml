world: grid.yaml
seeds: {first: 1, count: 1000000000}
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}:2:\d+: seeds
