world: sweep_world_is_sweep.yaml
seeds: [1]
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: \.yaml:\d+:\d+: 
