// The translation unit that builds the test programs' precompiled header (test/CMakeLists.txt);
// it defines nothing.
