extends: bf.yaml
experiment: {max_decisions: 99999999999999999999}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: experiment\.max_decisions: 
