extends: bf.yaml
teams: {home: {robots: 3}}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: teams\.home\.robots: 
