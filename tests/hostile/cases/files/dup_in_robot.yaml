extends: bf.yaml
teams:
  home:
    robots:
      - {start: [-1, 0, 0], start: [-1, 0.5, 0]}
# cmd: validate {file}
# exit: 2
# where: {file}:5:\d+: teams\.home\.robots\.0\.start: duplicate key
