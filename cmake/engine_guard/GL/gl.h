#error \
    "engine/ must not include <GL/gl.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
