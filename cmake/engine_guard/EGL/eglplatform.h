#error \
    "engine/ must not include <EGL/eglplatform.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
