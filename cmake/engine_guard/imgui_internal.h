#error "engine/ must not include <imgui_internal.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
