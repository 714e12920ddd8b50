#error \
    "engine/ must not include <EGL/eglext.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
