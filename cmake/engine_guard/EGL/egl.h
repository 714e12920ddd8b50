#error \
    "engine/ must not include <EGL/egl.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
