// The same check as handle_kinds.c, compiled as C++ (lantern.h in a C++ host).
#include "handle_kinds.c"
