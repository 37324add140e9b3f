# The seeded mutation fuzzer of the shipped configuration files (config_fuzz.py): every mutant is
# refused with a file and line, or runs to its end, within a time and memory limit. The normal
# pass runs 300 mutants (about a minute and a half on 2 cores); the sanitizer pass runs 10 without
# the address-space limit, which AddressSanitizer's shadow memory would exceed.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(FORESIGHT_SANITIZE)
  set(fuzz_mutants 10)
  set(fuzz_memory_mb 0)
else()
  set(fuzz_mutants 300)
  set(fuzz_memory_mb 4096)
endif()
add_test(NAME config_fuzz
         COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/config_fuzz.py"
                 --foresight "$<TARGET_FILE:foresight>" --source "${PROJECT_SOURCE_DIR}"
                 --seed 1 --mutants ${fuzz_mutants} --memory-mb ${fuzz_memory_mb}
                 --time-limit 120 --keep "${PROJECT_BINARY_DIR}/tests/config_fuzz")
# The longest test of the normal pass: started first (CTest runs the costliest first, and a clean
# clone has no measured costs yet), so that the short tests fill the other core around it.
set_tests_properties(config_fuzz PROPERTIES TIMEOUT 1200 COST 1000)
