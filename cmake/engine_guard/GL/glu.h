#error "engine/ must not include <GL/glu.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
