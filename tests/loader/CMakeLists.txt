# Loader failure cases: each fixture library is broken in one way, in its own directory layout.
set(FIXTURE_ROOT "${PROJECT_BINARY_DIR}/tests/loader_fixtures")

function(loader_fixture name directory)
  cmake_parse_arguments(ARG "ALLOW_UNDEFINED" "" "" ${ARGN})
  add_library(${name} MODULE fixtures/${name}.cpp)
  target_link_libraries(${name} PRIVATE Foresight::sdk foresight_warnings)
  set_target_properties(${name} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY "${FIXTURE_ROOT}/${directory}")
  add_dependencies(loader_test ${name})
endfunction()

foresight_add_test(loader_test SOURCES loader_test.cpp LIBS foresight_loader)
target_compile_definitions(loader_test PRIVATE FORESIGHT_LOADER_FIXTURES="${FIXTURE_ROOT}")
target_link_libraries(loader_test PRIVATE ${CMAKE_DL_LIBS})

loader_fixture(good good)
loader_fixture(not_a_plugin broken)
loader_fixture(wrong_abi broken)
loader_fixture(wrong_sizes broken)
loader_fixture(duplicate_in_manifest broken)
loader_fixture(unresolved_symbol broken)
loader_fixture(throwing_factory throwing)
loader_fixture(duplicate_a twins)
loader_fixture(duplicate_b twins)
# Libraries that kill the process that opens them: in a directory of their own, which no other
# suite scans.
loader_fixture(aborting_initialiser crashing_init)
loader_fixture(segfaulting_initialiser crashing_init)
configure_file(fixtures/not_elf.so.in "${FIXTURE_ROOT}/broken/libnot_elf.so" COPYONLY)
# The same plugins again, in a directory searched after `good`: they must be shadowed.
add_library(good_again MODULE fixtures/good.cpp)
target_link_libraries(good_again PRIVATE Foresight::sdk foresight_warnings)
set_target_properties(good_again PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${FIXTURE_ROOT}/shadow")
add_dependencies(loader_test good_again)
