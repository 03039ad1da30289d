extends: ""
# cmd: validate {file}
# exit: 2
# where: {file}:1:\d+: extends: 
