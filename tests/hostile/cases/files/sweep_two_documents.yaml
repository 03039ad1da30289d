world: grid.yaml
seeds: [1]
---
seeds: [2]
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}:\d+:\d+: 
