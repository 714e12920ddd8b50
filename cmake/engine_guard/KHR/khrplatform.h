#error \
    "engine/ must not include <KHR/khrplatform.h>: graphics live in render/ and app/ (docs/architecture.md §2)"
