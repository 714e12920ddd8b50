#!/usr/bin/env bash
# The format check itself: on a copy of the misformatted fixture it must fail and name the file.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
tmp=$(mktemp -d "$here/format/check.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cp "$here/format/misformatted.cpp.in" "$tmp/misformatted.cpp"
out=$("$here/check_format.sh" "$tmp" 2>&1) && { echo "the check passed a misformatted file: $out"; exit 1; }
case "$out" in *misformatted.cpp*"not formatted"*) echo "fired: $out"; exit 0 ;; esac
echo "the check failed without naming the file: $out"; exit 1
