#error \
    "engine/ must not include <GLFW/glfw3.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
