# cmake -DINPUT=file -DOUTPUT=file.cpp -DSYMBOL=name -P embed.cmake
# Writes a C++ source defining `const char* cogil::SYMBOL()`, the file's bytes as a string.
file(READ ${INPUT} hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
string(REGEX REPLACE "((,[^,]*){16})," "\\1,\n" bytes "${bytes}")
file(WRITE ${OUTPUT} "// Generated from ${INPUT} by cmake/embed.cmake: do not edit.\n"
                     "namespace cogil {\nnamespace {\nconst char kBytes[] = {\n${bytes}'\\0'};\n}\n"
                     "const char* ${SYMBOL}() { return kBytes; }\n}  // namespace cogil\n")
