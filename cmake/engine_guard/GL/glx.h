#error "engine/ must not include <GL/glx.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
