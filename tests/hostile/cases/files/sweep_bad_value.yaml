world: grid.yaml
set: {learning.alpha: -4}
seeds: [1]
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}:2:\d+: (set\.)?learning\.alpha
