// The translation unit that compiles the tests' shared precompiled header
// (cmake/GaitswarmWarnings.cmake, gaitswarm_test_pch); it defines nothing.
