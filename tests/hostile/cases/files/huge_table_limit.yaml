extends: bf.yaml
learning: {max_table_mb: 1}
training: {episodes: 1}
# cmd: train {file} --quiet --out out
# exit: 2
# where: \.yaml:\d+:\d+: experiment\.grid: .*max_table_mb
