# The Python module's tests (pytest, Debian python3-pytest), one CTest test per file, against
# the package assembled in the build tree.
set(python_test_environment
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "CTRLBENCH_EXECUTABLE=$<TARGET_FILE:ctrlbench>"
  "CTRLBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "CTRLBENCH_BUILD_DIR=${PROJECT_BINARY_DIR}"
  "CTRLBENCH_PYTHON_INSTALL_DIR=${CTRLBENCH_PYTHON_INSTALL_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "CTRLBENCH_SUPER_TWISTING_PLUGIN=$<TARGET_FILE:test_super_twisting>")
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file IN LISTS python_tests)
  get_filename_component(test_name ${test_file} NAME_WE)
  string(REGEX REPLACE "^test_" "" test_name ${test_name})
  add_test(NAME python.${test_name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${test_name} PROPERTIES
    ENVIRONMENT "${python_test_environment}" LABELS python TIMEOUT 600)
endforeach()
