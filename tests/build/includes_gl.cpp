// Compiled by the test Build.EngineRefusesGraphicsHeaders with engine's include guard: must fail.
#include <GL/gl.h>
int main() { return 0; }
