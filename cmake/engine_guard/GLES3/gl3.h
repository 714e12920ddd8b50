#error \
    "engine/ must not include <GLES3/gl3.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
