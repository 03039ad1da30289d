#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan + libFuzzer) in build/fuzz and runs
# each for SECONDS seconds (default 300) on its seed corpus (docs/reliability.md).
#   tools/fuzz/run.sh [SECONDS] [TARGET...]     e.g. tools/fuzz/run.sh 60 fuzz_table_file
# Crashes, leaks and hangs are written as build/fuzz/artifacts/<target>/crash-* (etc.) and make
# the script exit non-zero. JOBS (default 2) sets the build parallelism. KEEP_GOING=1 runs
# libFuzzer in fork mode (-fork=1 -ignore_crashes=1 ...): a finding is written and fuzzing goes
# on for the whole time, so that a known finding does not end every run in its first second.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-300}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] ||
  targets=(fuzz_world_loader fuzz_table_file fuzz_run_files fuzz_checkpoint fuzz_summary fuzz_metrics
    fuzz_weights_file)
build=build/fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPITCH_FUZZ=ON -DPITCH_BUILD_TESTS=OFF -DPITCH_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="$flags" >/dev/null
cmake --build "$build" -j "${JOBS:-2}" --target "${targets[@]}" make_table_seeds make_checkpoint_seeds \
  make_weights_seeds

# Seed corpora: the shipped worlds (also with overrides), small generated tables, run files.
corpus="$build/corpus"
for t in fuzz_world_loader fuzz_table_file fuzz_run_files fuzz_checkpoint fuzz_summary fuzz_metrics \
  fuzz_weights_file; do
  mkdir -p "$corpus/$t"
done
for w in $(find worlds -name '*.yaml'); do
  name=$(echo "$w" | tr '/' '_')
  cp "$w" "$corpus/fuzz_world_loader/$name"
  { cat "$w"; printf '\n#--set\nseed=7\ntraining.episodes=3\nlearning.alpha=visits\n'; } \
    >"$corpus/fuzz_world_loader/$name.set"
done
"$build/tools/fuzz/make_table_seeds" "$corpus/fuzz_table_file"
"$build/tools/fuzz/make_weights_seeds" "$corpus/fuzz_weights_file"
cp tools/fuzz/seeds/run_files/* "$corpus/fuzz_run_files/"
# Real checkpoints of three small trainings; summary.json and metrics.csv of the seed run
# without fuzz_run_files' selector byte, plus the hand-written variants in seeds/summary.
"$build/tools/fuzz/make_checkpoint_seeds" "$corpus/fuzz_checkpoint"
tail -c +2 tools/fuzz/seeds/run_files/summary >"$corpus/fuzz_summary/seed_summary.json"
cp tools/fuzz/seeds/summary/* "$corpus/fuzz_summary/"
tail -c +2 tools/fuzz/seeds/run_files/metrics >"$corpus/fuzz_metrics/seed_metrics.csv"
cp tools/fuzz/seeds/metrics/* "$corpus/fuzz_metrics/"
cp tests/golden/fuzz/world_loader/* "$corpus/fuzz_world_loader/" 2>/dev/null || true
cp tests/golden/fuzz/table_file/* "$corpus/fuzz_table_file/" 2>/dev/null || true
for t in run_files checkpoint summary metrics; do
  cp tests/golden/fuzz/$t/* "$corpus/fuzz_$t/" 2>/dev/null || true
done

status=0
for t in "${targets[@]}"; do
  mkdir -p "$build/artifacts/$t"
  echo "== $t for ${seconds}s"
  # Extensions from the shipped worlds make YAML mutations meaningful (dictionary not needed).
  keep_going=()
  [ "${KEEP_GOING:-0}" = 1 ] && keep_going=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/tools/fuzz/$t" "$corpus/$t" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 "${keep_going[@]}" \
    -artifact_prefix="$build/artifacts/$t/" 2>"$build/$t.log" || status=1
  # Fork mode prints no final stats: its last "#N: cov: ..." line counts the executions.
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|SUMMARY|ERROR" "$build/$t.log" || true
  grep -aE "^#[0-9]+: cov:" "$build/$t.log" | tail -1 || true
  echo "corpus: $(ls "$corpus/$t" | wc -l) inputs"
  if [ -n "$(ls -A "$build/artifacts/$t")" ]; then
    echo "findings: $(ls "$build/artifacts/$t" | wc -l) in $build/artifacts/$t"
    status=1
  fi
done
exit $status
