extends: grid.yaml
---
[1, 2
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: 
