#error \
    "engine/ must not include <epoxy/gl.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
