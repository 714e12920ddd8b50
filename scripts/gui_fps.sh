#!/usr/bin/env bash
# gui_fps.sh SAR SENSORS SECONDS [sar gui flags...]: the windowed trainer on a private Xvfb display
# at 1280 x 800, training at one step per frame (--play), quitting by itself after SECONDS
# (--quit-after); prints its quit lines: frames per second since the UI was ready, steps, and the
# frame-time breakdown (app/gui/frame_profile.h). Add --frame-sync to give every GL stage its own
# drawing time. Needs Xvfb (apt-get install xvfb).
set -eu
sar=$1; sensors=$2; secs=$3; shift 3
d=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$d/display" 2>"$d/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null; rm -rf "$d"' EXIT
for _ in $(seq 100); do [ -s "$d/display" ] && break; sleep 0.1; done
[ -s "$d/display" ] || { cat "$d/xvfb.log"; echo "error: Xvfb did not start" >&2; exit 1; }
DISPLAY=":$(head -n1 "$d/display")" "$sar" gui --sensors "$sensors" --play --quit-after "$secs" \
  "$@" 2>"$d/gui.log" || { cat "$d/gui.log" >&2; exit 1; }
grep -E "^gui: (quit|frame)" "$d/gui.log"
