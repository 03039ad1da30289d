world: grid.yaml
seeds: [1]
sede: 3
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}:3:\d+: sede: unknown key
