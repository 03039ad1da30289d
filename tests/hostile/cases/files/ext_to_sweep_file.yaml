extends: s.yaml
# cmd: validate {file}
# exit: 2
# where: s\.yaml:\d+:\d+: 
#== file s.yaml
world: grid.yaml
seeds: [1]
