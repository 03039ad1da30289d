extends: bf.yaml
field: {length: 1e300}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: field\.length: 
