#error "engine/ must not include <GL/gl.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
