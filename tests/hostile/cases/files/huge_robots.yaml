extends: bf.yaml
teams:
  home:
    robots: [{start: [-1.8, 0.3, 0]}, {start: [-1.5, 0.3, 0]}, {start: [-1.2, 0.3, 0]}, {start: [-0.9, 0.3, 0]}, {start: [-0.6, 0.3, 0]}, {start: [-0.3, 0.3, 0]}, {start: [-0.0, 0.3, 0]}, {start: [0.3, 0.3, 0]}]
# cmd: validate {file}
# exit: 2
# where: {file}:\d+:\d+: teams\.home\.robots
