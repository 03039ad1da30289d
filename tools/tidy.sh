#!/usr/bin/env bash
# Runs clang-tidy-14 (checks in .clang-tidy) over the project's sources (agents, learning,
# render, sim, tools, worlds; not tests) and exits non-zero when it reports anything.
#   tools/tidy.sh [BUILD_DIR]     default build/release (configured if missing)
# JOBS (default 2) files are checked in parallel.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
if [ ! -f "$build/compile_commands.json" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
mapfile -t files < <(git ls-files 'agents/*.cpp' 'learning/*.cpp' 'render/*.cpp' 'sim/*.cpp' \
  'tools/*.cpp' 'worlds/*.cpp' | grep -v '^tools/fuzz/' |
  while read -r f; do grep -q "\"file\": \".*/$f\"" "$build/compile_commands.json" && echo "$f"; done)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
start=$(date +%s)
printf '%s\n' "${files[@]}" | xargs -P "${JOBS:-2}" -n 1 \
  clang-tidy-14 -p "$build" --quiet 2>/dev/null >"$log" || true
findings=$(grep -c -E '^[^ ].*: (warning|error): ' "$log" || true)
grep -E -A3 '^[^ ].*: (warning|error): ' "$log" || true
echo "tidy: ${#files[@]} files, $findings findings, $(( $(date +%s) - start ))s"
[ "$findings" -eq 0 ]
