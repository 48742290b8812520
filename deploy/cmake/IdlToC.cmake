# Runs Cyclone's idlc on IDL (absolute) with its output in the current directory, then writes the
# source's name where idlc wrote its absolute path, so that every clone generates the same
# headers and shares the compile cache. Arguments: IDLC, IDL, INCLUDE_DIR, EXTENSIBILITY.
execute_process(
  COMMAND ${IDLC} -x ${EXTENSIBILITY} -I ${INCLUDE_DIR} -o . ${IDL}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "idlc failed on ${IDL} (${status})")
endif()
file(REAL_PATH ${IDL} idl_real)
get_filename_component(stem ${IDL} NAME_WE)
get_filename_component(idl_name ${IDL} NAME)
foreach(output ${stem}.h ${stem}.c)
  file(READ ${output} text)
  string(REPLACE "${idl_real}" "${idl_name}" text "${text}")
  file(WRITE ${output} "${text}")
endforeach()
