#!/usr/bin/env bash
# xvfb_input.sh SAR OUTDIR: the windowed `sar gui` on a private Xvfb display, driven by real X
# input (xdotool: XTEST pointer and key events, keys held down for a while as a person would),
# checked through the lines the app prints on stderr for every command it applies. It fails when
# an input is ignored: each step waits for the line that input must produce.
# Exit status 77 (CTest: skipped) only when Xvfb or xdotool is not installed.
set -u
sar=$1
out=$2
for tool in Xvfb xdotool; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIPPED: $tool is not installed (apt-get install xvfb xdotool); the windowed GUI test needs it"
    exit 77
  fi
done
rm -rf "$out"
mkdir -p "$out"
log=$out/gui.log
shot=$out/window.png

xvfb_pid=""
gui_pid=""
cleanup() {
  [ -n "$gui_pid" ] && kill "$gui_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
  wait 2>/dev/null
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  echo "--- sar gui stderr:"
  cat "$log"
  exit 1
}

# A display number of our own: Xvfb picks a free one and writes it to fd 3.
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$out/display" 2>"$out/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 100); do [ -s "$out/display" ] && break; sleep 0.1; done
[ -s "$out/display" ] || { cat "$out/xvfb.log"; echo "FAIL: Xvfb did not start"; exit 1; }
export DISPLAY=":$(head -n1 "$out/display")"

LP_NUM_THREADS=1 "$sar" gui --sensors geometric --seed 2 --screenshot "$shot" 2>"$log" &
gui_pid=$!

# wait_for REGEX [SECONDS]: waits until the log has a line matching REGEX; prints the last one.
wait_for() {
  local deadline=$((SECONDS + ${2:-30}))
  while [ $SECONDS -lt "$deadline" ]; do
    if grep -Eq -- "$1" "$log"; then grep -E -- "$1" "$log" | tail -n1; return 0; fi
    kill -0 "$gui_pid" 2>/dev/null || fail "sar gui exited while waiting for '$1'"
    sleep 0.1
  done
  fail "no line matching '$1' within ${2:-30} s"
}
count() { grep -Ec -- "$1" "$log"; }
field() { sed -nE "s/.*$1.*/\1/p" | tail -n1; }   # field REGEX-with-one-group < line
step_of() { field 'step ([0-9]+), episode'; }
pose_of() { field 'pose \(([^)]*)\)' | tr -d ' '; }

ready=$(wait_for '^gui: ready' 90)
play_xy=$(echo "$ready" | field 'play button at ([0-9]+,[0-9]+)')
teleop_xy=$(echo "$ready" | field 'teleop mode at ([0-9]+,[0-9]+)')
[ -n "$play_xy" ] && [ -n "$teleop_xy" ] || fail "cannot read the button positions from: $ready"
wid=$(xdotool search --sync --onlyvisible --name '^sar gui$' | head -n1)
[ -n "$wid" ] || fail "no window named 'sar gui'"
xdotool windowfocus --sync "$wid" 2>/dev/null

click() {  # click X,Y inside the window: move, let a frame see the pointer, press, hold, release
  xdotool mousemove --window "$wid" "${1%,*}" "${1#*,}"
  sleep 0.3
  xdotool mousedown 1
  sleep 0.15
  xdotool mouseup 1
}
press() {  # press KEY, held long enough for several frames
  xdotool keydown "$1"
  sleep 0.15
  xdotool keyup "$1"
}

# 1. A click on Play starts the run (the app starts paused).
click "$play_xy"
wait_for '^gui: play -> mode train, running' 10 >/dev/null
sleep 1.5
# 2. Space pauses it, after some steps were taken.
press space
paused=$(wait_for '^gui: toggle-pause -> .*paused' 10)
k=$(echo "$paused" | step_of)
[ "${k:-0}" -gt 0 ] || fail "paused at step '${k:-}': Play did not run any step"
# 3. N takes exactly one step.
press n
stepped=$(wait_for '^gui: step -> ' 10)
[ "$(echo "$stepped" | step_of)" -eq $((k + 1)) ] || fail "N: expected step $((k + 1)), got: $stepped"
# 4. Teleop: click the mode; R puts the robot back at the start, facing into the room; then
#    drive forward with Up and turn with Left (and A).
click "$teleop_xy"
wait_for '^gui: mode teleop -> mode teleop' 10 >/dev/null
press r
reset=$(wait_for '^gui: reset -> mode teleop' 10)
before=$(echo "$reset" | pose_of)
[ "$before" = "-4.000,-4.000,0.785" ] || fail "R did not reset the robot to the start: $reset"
press Up
fwd=$(wait_for '^gui: teleop F -> ' 20)
[ "$(echo "$fwd" | step_of)" -eq $((k + 2)) ] || fail "Up: expected step $((k + 2)), got: $fwd"
after=$(echo "$fwd" | pose_of)
awk -v a="$before" -v b="$after" 'BEGIN { split(a, p, ","); split(b, q, ",");
  d = sqrt((q[1] - p[1])^2 + (q[2] - p[2])^2); exit !(d > 0.3) }' ||
  fail "Up did not move the robot: $before -> $after"
press Left
left=$(wait_for '^gui: teleop L30 -> ' 20)
awk -v a="$after" -v b="$(echo "$left" | pose_of)" 'BEGIN { split(a, p, ","); split(b, q, ",");
  d = q[3] - p[3]; pi = 3.14159265; while (d > pi) d -= 2 * pi; while (d < -pi) d += 2 * pi;
  exit !(d > 0.2) }' || fail "Left did not turn the robot left: $after -> $(echo "$left" | pose_of)"
press a
wait_for '^gui: teleop L30 -> .*step '$((k + 4))',' 20 >/dev/null
# 5. P saves a screenshot of the window's size.
press p
wait_for "^gui: screenshot $shot \\(1280x800\\)" 20 >/dev/null
[ -s "$shot" ] || fail "no screenshot at $shot"
size=$(od -An -tx1 -j16 -N8 "$shot" | tr -d ' \n')
[ "$size" = "0000050000000320" ] || fail "screenshot is not a 1280x800 PNG (IHDR $size)"
# 6. Esc quits cleanly.
press Escape
for _ in $(seq 100); do kill -0 "$gui_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$gui_pid" 2>/dev/null && fail "Esc did not quit"
wait "$gui_pid"
rc=$?
gui_pid=""
[ "$rc" -eq 0 ] || fail "exit status $rc after Esc"
grep -E '^gui: quit after' "$log"
[ "$(count '^gui: (play|toggle-pause|step|mode|reset|teleop) ')" -ge 7 ] || fail "missing command lines"
echo "PASS: clicks on Play and teleop, keys Space, N, R, Up, Left, A, P and Esc all took effect"
exit 0
