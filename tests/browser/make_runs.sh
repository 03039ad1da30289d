#!/usr/bin/env bash
# The runs the browser tests replay: PITCH OUT -> OUT/{ball_finding,shoot,team,sim}-* with
# images/replay.html each, and OUT/report (pitch report over two ball-finding and two team seeds).
set -euo pipefail
pitch="$1"
out="$2"
worlds="$(cd "$(dirname "$0")/../../worlds" && pwd)"
rm -rf "$out"
mkdir -p "$out"
cd "$out"
"$pitch" train "$worlds/ball_finding_402.yaml" --episodes 30 --record-episodes 1,10,last \
  --seed 1 --quiet --out bf1
"$pitch" train "$worlds/ball_finding_402.yaml" --episodes 30 --record-episodes 1,10,last \
  --seed 2 --quiet --out bf2
"$pitch" train "$worlds/confrontation_2v2.yaml" --episodes 12 --record-episodes 1,last \
  --seed 1 --quiet --out team1
"$pitch" train "$worlds/confrontation_2v2.yaml" --episodes 12 --record-episodes 1,last \
  --seed 2 --quiet --out team2
"$pitch" train "$worlds/shoot_vs_keeper.yaml" --episodes 60 --record-episodes 1,last --quiet \
  --out shoot
"$pitch" simulate "$worlds/msrs_field.yaml" --seconds 8 --quiet --out sim >/dev/null
for run in bf1 team1 shoot sim; do "$pitch" render "$run" --html --quiet; done
"$pitch" report bf1 bf2 team1 team2 --out report --quiet
# A run directory named with hostile text (tests/browser/hostile.test.js): a quote that would end
# an attribute, an event handler, "<!--" and "<script"; no '/', so it is a directory name.
hostile='x" onload="window.pwned=1;document.title=1337" y="<!--<script>window.pwned=2<img src=z onerror="window.pwned=3">'
printf '%s' "$hostile" > hostile_name.txt
cp -r bf2 "$hostile"
"$pitch" report bf1 "$hostile" --out report_hostile --quiet
echo "browser runs: $out"
