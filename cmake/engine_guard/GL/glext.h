#error \
    "engine/ must not include <GL/glext.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
