#error "engine/ must not include <epoxy/gl.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
