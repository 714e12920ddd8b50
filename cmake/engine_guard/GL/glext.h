#error "engine/ must not include <GL/glext.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
