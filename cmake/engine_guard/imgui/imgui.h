#error "engine/ must not include <imgui/imgui.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
