#error \
    "engine/ must not include <imgui.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
