extends: adir
# cmd: validate {file}
# exit: 2
# where: (adir|{file}:1:\d+: extends)
# setup: mkdir {cwd}/adir
