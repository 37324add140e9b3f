# The plot scripts (scripts/plot_*.py) on small fixtures, with Debian's python3-matplotlib.
find_program(FORESIGHT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME plot_scripts
         COMMAND "${FORESIGHT_PYTHON3}" -m unittest discover -s "${CMAKE_CURRENT_SOURCE_DIR}" -p "*_test.py" -v
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(plot_scripts PROPERTIES TIMEOUT 120 ENVIRONMENT "MPLBACKEND=Agg")
