#error \
    "engine/ must not include <imgui/imgui.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
