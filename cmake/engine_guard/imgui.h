#error "engine/ must not include <imgui.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
