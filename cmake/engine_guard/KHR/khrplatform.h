#error "engine/ must not include <KHR/khrplatform.h>: graphics live in render/ and app/ (DESIGN.md section 2)"
