#error \
    "engine/ must not include <imgui_internal.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
