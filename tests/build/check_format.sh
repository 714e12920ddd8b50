#!/usr/bin/env bash
# check_format.sh DIR...: fails, naming each file, when a C++ source under DIR is not formatted as
# the repository's .clang-format says (Debian's clang-format). Build.SourcesAreFormatted runs it
# on the tree; Build.FormatCheckFires on a misformatted fixture. To format: see README "Tests".
set -u
command -v clang-format >/dev/null || { echo "clang-format is not installed (scripts/setup.sh installs it)"; exit 1; }
bad=0
while IFS= read -r -d '' f; do
  if ! clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then
    echo "$f: not formatted (clang-format -i $f)"
    bad=$((bad + 1))
  fi
done < <(find "$@" \( -name '*.h' -o -name '*.cpp' \) -print0 | sort -z)
[ $bad = 0 ] || { echo "$bad file(s) not formatted"; exit 1; }
echo "every source is formatted"
