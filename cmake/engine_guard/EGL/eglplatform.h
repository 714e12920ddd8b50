#error "engine/ must not include <EGL/eglplatform.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
