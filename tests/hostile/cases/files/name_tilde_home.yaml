extends: grid.yaml
name: "~/x"
training: {episodes: 2}
# cmd: train {file} --quiet
# exit: 2
# where: {file}:2:\d+: name: 
# xfail: name is used in the default run directory unchecked (exit 0; writes outside runs/)
