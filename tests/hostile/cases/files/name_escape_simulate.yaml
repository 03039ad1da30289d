extends: bf.yaml
name: ../../../sim_escaped
# cmd: simulate {file} --seconds 0.01 --quiet
# exit: 2
# where: {file}:2:\d+: name: 
# xfail: name is used in the default run directory unchecked (exit 0; writes outside runs/)
