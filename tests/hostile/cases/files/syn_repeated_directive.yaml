%YAML 1.2
%YAML 1.2
---
extends: grid.yaml
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: .*YAML syntax
