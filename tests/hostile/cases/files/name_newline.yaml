extends: grid.yaml
name: "a\nb"
training: {episodes: 2}
# cmd: train {file} --quiet
# exit: 2
# where: {file}:2:\d+: name: 
