extends: grid.yaml
name: "..\\..\\x"
training: {episodes: 2}
# cmd: train {file} --quiet
# exit: 2
# where: {file}:2:\d+: name: 
