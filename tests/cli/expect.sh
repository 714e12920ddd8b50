#!/usr/bin/env bash
# expect.sh RC PATTERN CMD...: runs CMD, passes when it exits with RC and its stderr, a single
# line, matches the extended regex PATTERN. Used for the CLI's "error: ... / exit 2" contract.
set -u
want_rc=$1; pattern=$2; shift 2
err=$("$@" 2>&1 >/dev/null); rc=$?
if [ "$rc" -ne "$want_rc" ]; then echo "exit status $rc, expected $want_rc; stderr: $err"; exit 1; fi
if [ "$want_rc" -ne 0 ] && [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then
  echo "expected exactly one line on stderr, got: $err"; exit 1
fi
if ! printf '%s\n' "$err" | grep -Eq -- "$pattern"; then echo "stderr '$err' does not match '$pattern'"; exit 1; fi
exit 0
