#error \
    "engine/ must not include <GL/glu.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
