extends: bf.yaml
teams:
  home:
    robots:
      - strat: [-1.0, 0.0, 0.0]
# cmd: validate {file}
# exit: 2
# where: {file}:5:\d+: teams\.home\.robots\.0\.(strat|start)
