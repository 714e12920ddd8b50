#!/bin/sh
# Usage: links_no_gl.sh BINARY. Fails, naming them, if BINARY loads libGL, libEGL or libOpenGL
# (or their libGLX / libGLdispatch kin); a binary ldd cannot read fails too, so nothing passes
# by accident.
set -u
libs=$(ldd "$1") || { echo "error: ldd $1 failed"; exit 1; }
if printf '%s\n' "$libs" | grep -E 'lib(GL|EGL|OpenGL)'; then
  echo "error: $1 links GL"
  exit 1
fi
echo "$1 links no GL"
