extends: adir
# cmd: validate {file}
# exit: 2
# where: (adir|{file}:1:\d+: extends)
# setup: mkdir {cwd}/adir
# xfail: a directory as extends is read as an empty base (exit 0)
