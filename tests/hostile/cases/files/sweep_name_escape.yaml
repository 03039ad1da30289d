name: ../../../sweep_escaped
world: grid.yaml
seeds: [1]
# cmd: sweep {file} --quiet
# exit: 2
# where: {file}:1:\d+: name: 
