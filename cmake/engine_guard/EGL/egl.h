#error "engine/ must not include <EGL/egl.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
