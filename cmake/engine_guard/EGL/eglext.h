#error "engine/ must not include <EGL/eglext.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
