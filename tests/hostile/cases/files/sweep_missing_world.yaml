seeds: [1]
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}(:\d+:\d+)?: world
