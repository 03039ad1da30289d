extends: b.yaml
# cmd: validate {file}
# exit: 2
# where: \.yaml:1:\d+: extends: .*cycle
#== file b.yaml
extends: ext_two_cycle.yaml
