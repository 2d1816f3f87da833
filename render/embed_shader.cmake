# Wraps one GLSL file into a C++ header holding it as a raw string literal.
file(READ "${INPUT}" source)
get_filename_component(name "${INPUT}" NAME)
string(MAKE_C_IDENTIFIER "${name}" identifier)
file(WRITE "${OUTPUT}" "#pragma once\ninline constexpr const char* k_${identifier} = R\"glsl(${source})glsl\";\n")
