# Writes OUT, a C++ file defining `extern const char SYMBOL[]` holding the text of IN.
file(READ ${IN} content)
string(FIND "${content}" ")embedded\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )embedded\"")
endif()
# The file's name only: a path would make each clone's output differ and miss the compile cache.
get_filename_component(name ${IN} NAME)
file(WRITE ${OUT} "// Generated from ${name}; do not edit.\nextern const char ${SYMBOL}[];\nconst char ${SYMBOL}[] = R\"embedded(${content})embedded\";\n")
