# The Python package ctrlbench: the extension module ctrlbench._ctrlbench (pybind11, over the
# library) and the pure-Python part beside it (python/ctrlbench/). Both are assembled in
# BUILD/python/ctrlbench, so `PYTHONPATH=BUILD/python python3 -c "import ctrlbench"` works from
# the build tree, and `cmake --install` puts the same folder under CTRLBENCH_PYTHON_INSTALL_DIR.

add_library(ctrlbench_python_module MODULE
  bindings/module.cpp
  bindings/catalogue_bindings.cpp
  bindings/interruptible.cpp
  bindings/nominal_model.cpp
  bindings/python_controller.cpp
  bindings/python_parameters.cpp
  bindings/run_handle.cpp
  bindings/suite_bindings.cpp
  # The interpreter binds malloc before the module loads: nothing can count allocations here.
  ${PROJECT_SOURCE_DIR}/core/diagnostics/allocation_counter_unavailable.cpp)
target_link_libraries(ctrlbench_python_module PRIVATE
  pybind11::module "$<LINK_LIBRARY:WHOLE_ARCHIVE,ctrlbench::library_archive>" ctrlbench_warnings)
target_include_directories(ctrlbench_python_module PRIVATE ${PROJECT_SOURCE_DIR})
pybind11_extension(ctrlbench_python_module)  # the interpreter's suffix, no "lib" prefix
set(package_dir ${PROJECT_BINARY_DIR}/python/ctrlbench)
set_target_properties(ctrlbench_python_module PROPERTIES
  OUTPUT_NAME _ctrlbench
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The bindings' sources are few and each instantiates much of pybind11: two batches build them
# side by side.
set_target_properties(ctrlbench_python_module PROPERTIES UNITY_BUILD_BATCH_SIZE 5)

# The pure-Python files, copied next to the module (CMake configures again when one changes).
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ctrlbench/*.py)
foreach(source IN LISTS package_sources)
  get_filename_component(file_name ${source} NAME)
  configure_file(${source} ${package_dir}/${file_name} COPYONLY)
endforeach()

set(CTRLBENCH_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the Python package, relative to the prefix")
install(TARGETS ctrlbench_python_module LIBRARY DESTINATION ${CTRLBENCH_PYTHON_INSTALL_DIR}/ctrlbench)
install(FILES ${package_sources} DESTINATION ${CTRLBENCH_PYTHON_INSTALL_DIR}/ctrlbench)
