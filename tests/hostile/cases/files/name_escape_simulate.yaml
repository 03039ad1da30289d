extends: bf.yaml
name: ../../../sim_escaped
# cmd: simulate {file} --seconds 0.01 --quiet
# exit: 2
# where: {file}:2:\d+: name: 
