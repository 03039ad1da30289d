extends: /etc/passwd
# cmd: validate {file}
# exit: 2
# where: (/etc/passwd|{file}:1:\d+: extends)
