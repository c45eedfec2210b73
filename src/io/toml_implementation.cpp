// toml++'s implementation, compiled once into io (TOML_HEADER_ONLY=0
// everywhere, see CMakeLists.txt): hexray binds no libtomlplusplus.so at
// start-up, where every shared object costs a process page faults and
// relocations before main().
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
