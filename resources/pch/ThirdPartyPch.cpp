// The host of the project's shared precompiled header (VISGUIDE_PCH in the top-level
// CMakeLists.txt): CMake compiles the header once for this target and every core module, command
// line and test target reuses it.
