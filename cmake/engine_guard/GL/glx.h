#error \
    "engine/ must not include <GL/glx.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
