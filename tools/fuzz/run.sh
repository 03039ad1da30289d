#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan + libFuzzer) in build/fuzz and runs
# each for SECONDS seconds (default 300) on its seed corpus (docs/reliability.md).
#   tools/fuzz/run.sh [SECONDS] [TARGET...]     e.g. tools/fuzz/run.sh 60 fuzz_table_file
# Crashes, leaks and hangs are written as build/fuzz/artifacts/<target>/crash-* (etc.) and make
# the script exit non-zero. JOBS (default 2) sets the build parallelism.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-300}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_world_loader fuzz_table_file fuzz_run_files)
build=build/fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPITCH_FUZZ=ON -DPITCH_BUILD_TESTS=OFF -DPITCH_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="$flags" >/dev/null
cmake --build "$build" -j "${JOBS:-2}" --target "${targets[@]}" make_table_seeds

# Seed corpora: the shipped worlds (also with overrides), small generated tables, run files.
corpus="$build/corpus"
mkdir -p "$corpus/fuzz_world_loader" "$corpus/fuzz_table_file" "$corpus/fuzz_run_files"
for w in $(find worlds -name '*.yaml'); do
  name=$(echo "$w" | tr '/' '_')
  cp "$w" "$corpus/fuzz_world_loader/$name"
  { cat "$w"; printf '\n#--set\nseed=7\ntraining.episodes=3\nlearning.alpha=visits\n'; } \
    >"$corpus/fuzz_world_loader/$name.set"
done
"$build/tools/fuzz/make_table_seeds" "$corpus/fuzz_table_file"
cp tools/fuzz/seeds/run_files/* "$corpus/fuzz_run_files/"
cp tests/golden/fuzz/world_loader/* "$corpus/fuzz_world_loader/" 2>/dev/null || true
cp tests/golden/fuzz/table_file/* "$corpus/fuzz_table_file/" 2>/dev/null || true
cp tests/golden/fuzz/run_files/* "$corpus/fuzz_run_files/" 2>/dev/null || true

status=0
for t in "${targets[@]}"; do
  mkdir -p "$build/artifacts/$t"
  echo "== $t for ${seconds}s"
  # Extensions from the shipped worlds make YAML mutations meaningful (dictionary not needed).
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/tools/fuzz/$t" "$corpus/$t" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$t/" 2>"$build/$t.log" || status=1
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|SUMMARY|ERROR" "$build/$t.log" || true
done
exit $status
