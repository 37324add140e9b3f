# cmake -DCASE=... -DFIXTURE=... -DWORK=... -DFORESIGHT_CMAKE_DIR=... -DEXPECT=... -P run_case.cmake
# Copies the fixture tree to WORK, adds a source with a ".." include for that case, configures it
# and checks the outcome: EXPECT is "accepted" or the text the refusal must contain.
file(REMOVE_RECURSE "${WORK}")
file(COPY "${FIXTURE}/" DESTINATION "${WORK}/src")
if(CASE STREQUAL "includes_through_dot_dot")
  file(WRITE "${WORK}/src/plugins/kind/a/a.hpp" "#pragma once\n#include \"../b/b.hpp\"\n")
endif()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${WORK}/src" -B "${WORK}/build" "-DCASE=${CASE}"
          "-DFORESIGHT_CMAKE_DIR=${FORESIGHT_CMAKE_DIR}"
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(EXPECT STREQUAL "accepted")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "case ${CASE}: a tree within the boundaries was refused:\n${output}")
  endif()
else()
  if(result EQUAL 0)
    message(FATAL_ERROR "case ${CASE}: configured, but the check should have refused it")
  endif()
  string(REPLACE "\n" " " flat "${output}")
  string(REGEX REPLACE " +" " " flat "${flat}")
  string(FIND "${flat}" "${EXPECT}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "case ${CASE}: refused without '${EXPECT}':\n${output}")
  endif()
endif()
message(STATUS "case ${CASE}: as expected")
