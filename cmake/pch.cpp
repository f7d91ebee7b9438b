// The translation unit that builds the precompiled headers of CMakeLists.txt (COGIL_PCH).
