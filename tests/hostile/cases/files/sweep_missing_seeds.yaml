world: grid.yaml
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}(:\d+:\d+)?: seeds
