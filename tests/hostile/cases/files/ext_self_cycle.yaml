extends: ext_self_cycle.yaml
# cmd: validate {file}
# exit: 2
# where: ext_self_cycle\.yaml:1:\d+: extends: .*cycle
