// Compiled by Build.SimbodyRefusesNdebug with -DNDEBUG: must fail with the guard's message.
#include "engine/sim/simbody.h"
int main() { return 0; }
