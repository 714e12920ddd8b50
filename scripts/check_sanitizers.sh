#!/usr/bin/env bash
# Sanitizer and fuzz checks, run by `quickstart.sh test` after the normal suite:
#   1. the engine unit tests built with ASan + UBSan (the asan preset, build-asan), run by CTest;
#   2. the libFuzzer targets of the file readers (tests/fuzz, clang, build-fuzz), each fuzzed for
#      SAR_FUZZ_SECONDS (default 20) from the seeds in assets/, tests/fuzz/corpus/ and the kept
#      regressions in tests/fuzz/regressions/.
# Fails on any sanitizer report, leak, crash, uncaught exception, timeout or memory blow-up.
# A fuzzer's failing input is left in build-fuzz/artifacts/<reader>/: fix the bug, then keep the
# input in tests/fuzz/regressions/<reader>/, which that reader's unit tests replay.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SAR_JOBS:-2}
fuzz_seconds=${SAR_FUZZ_SECONDS:-20}

echo "== check_sanitizers: engine unit tests under ASan + UBSan (build-asan)"
[ -f build-asan/CMakeCache.txt ] || cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"
ctest --preset asan

echo "== check_sanitizers: fuzzing the config, world and checkpoint readers (build-fuzz)"
[ -f build-fuzz/CMakeCache.txt ] ||
  cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build build-fuzz -j "$jobs"

# fuzz READER SEED...: fuzzes build-fuzz/READER_fuzz, growing build-fuzz/corpus/READER.
fuzz() {
  local reader=$1
  shift
  local corpus=build-fuzz/corpus/$reader artifacts=build-fuzz/artifacts/$reader
  mkdir -p "$corpus" "$artifacts"
  cp "$@" "$corpus"/
  if [ -d "tests/fuzz/regressions/$reader" ]; then
    find "tests/fuzz/regressions/$reader" -maxdepth 1 -type f ! -name '.*' -exec cp {} "$corpus"/ \;
  fi
  echo "-- ${reader}_fuzz for ${fuzz_seconds} s"
  if ! "build-fuzz/${reader}_fuzz" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" >"$artifacts/log.txt" 2>&1; then
    tail -n 60 "$artifacts/log.txt"
    echo "error: ${reader}_fuzz failed; its input is in $artifacts/ (log: $artifacts/log.txt)" >&2
    exit 1
  fi
  grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$artifacts/log.txt" | tr '\n' ' '
  echo
}

fuzz config assets/config/paper.yaml
fuzz world assets/worlds/paper_room.yaml assets/worlds/two_rooms.yaml \
  assets/worlds/generated/search_medium_example.yaml
fuzz checkpoint tests/fuzz/corpus/checkpoint/*.ckpt
echo "== check_sanitizers: passed"
