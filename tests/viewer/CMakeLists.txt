# The replay page of `foresight view` in headless Chromium (Debian's chromium, driven over its
# DevTools protocol by chromium.py): the main job's page and an A/B pair's from a bench folder,
# opened from the file system with no network; console, scene data, slider positions against the
# run logs, a screenshot that is not blank (viewer_test.py says what it checks).
#
# Not in the sanitizer pass: what it adds to the view's unit tests (view_test, which run there) is
# the browser, not memory checks, and under the sanitizers its runs take a minute, not seconds.
if(FORESIGHT_SANITIZE)
  return()
endif()
find_program(FORESIGHT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(FORESIGHT_CHROMIUM chromium PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME viewer_browser
         COMMAND "${FORESIGHT_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.py"
                 --foresight "$<TARGET_FILE:foresight>" --source-dir "${PROJECT_SOURCE_DIR}"
                 --work "${CMAKE_CURRENT_BINARY_DIR}/viewer_work" --chromium "${FORESIGHT_CHROMIUM}"
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(viewer_browser PROPERTIES TIMEOUT 300)
