#error \
    "engine/ must not include <GL/glcorearb.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
