#!/usr/bin/env bash
# The README's quick start. `quickstart.sh` sets up, builds and runs the main job: the GUI trainer
# when a display is there and the GUI is built, otherwise the headless demo: PNG frames, a short
# training run and an evaluation, with their CSVs and the checkpoint, in out/.
# `quickstart.sh test` sets up, builds and runs the whole test suite, then the sanitizer and fuzz
# checks (scripts/check_sanitizers.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

case "${1:-run}" in
  test)
    ctest --preset release
    bash scripts/check_sanitizers.sh
    ;;
  run)
    if [ -n "${DISPLAY:-}" ] && ./build/sar gui --help >/dev/null 2>&1; then
      exec ./build/sar gui
    fi
    ./build/sar demo --out out
    ./build/sar train --steps 300 --sensors geometric --seed 1 --save out/agent.ckpt --log out/train.csv
    ./build/sar eval --policy rl --load out/agent.ckpt --max-steps 300 --sensors geometric --seed 1 --out out/eval.csv
    ;;
  *)
    echo "error: unknown mode '$1' (expected: run or test)" >&2
    exit 2
    ;;
esac
