#error "engine/ must not include <GL/glcorearb.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
