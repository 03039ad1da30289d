world: grid.yaml
seeds: [1]
quick: {seeds: [1], set: {training.episodes: -1}}
# cmd: sweep {file} --quiet --out sw
# exit: 2
# where: {file}:3:\d+: .*training\.episodes
