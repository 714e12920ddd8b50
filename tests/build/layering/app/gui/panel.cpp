// Build.LayeringCheckFires: gui may include app/common, render and system headers, not app/cli.
#include <vector>
#include "app/cli/z.h"
#include "app/common/sensing.h"
#include "render/egl_context.h"
