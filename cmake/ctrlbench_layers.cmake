# The library's layers: one static target per layer, each linking only the layers it may use.
# The targets share one include root, so a compiler would accept an upward #include; the
# layer check (cmake/check_layers.py) is a build step before every layer's compilation and
# fails the build on an include that leaves a layer's declared dependencies, or on a cycle
# among the declarations. docs/architecture.md draws the graph.
#
# ctrlbench_layer(NAME
#   PATHS   folders (ending in /) and files this layer owns; the longest matching path wins,
#           so a file may be owned apart from its folder (the plugin SDK's interface headers)
#   DEPENDS the layers it includes directly (their own dependencies come with them)
#   EXCLUDE regular expressions of sources that are not compiled into the layer
#   SOURCES sources outside its paths (generated ones)
#   RECURSIVE  its folders' subfolders are its own too (the top layer)
#   SDK     part of the plugin SDK: compiled for linking into plugins, without the library's
#           feature definitions)
# A layer without sources is an INTERFACE target. The layer named "library" is the top: the
# self-registering components, linked whole-archive by its consumers.

set_property(GLOBAL PROPERTY CTRLBENCH_LAYERS "")
find_program(CTRLBENCH_PYTHON3 NAMES python3 REQUIRED)

function(ctrlbench_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 layer "SDK;RECURSIVE" "" "PATHS;DEPENDS;EXCLUDE;SOURCES")
  set(sources ${layer_SOURCES})
  foreach(path IN LISTS layer_PATHS)
    if(path MATCHES "/$")
      if(layer_RECURSIVE)
        file(GLOB_RECURSE folder_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${path}*.cpp)
      else()
        file(GLOB folder_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${path}*.cpp)
      endif()
      list(APPEND sources ${folder_sources})
    elseif(path MATCHES "\\.cpp$")
      list(APPEND sources ${PROJECT_SOURCE_DIR}/${path})
    endif()
  endforeach()
  foreach(pattern IN LISTS layer_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${pattern}")
  endforeach()
  set(target ctrlbench_${name})
  set(dependencies)
  foreach(dependency IN LISTS layer_DEPENDS)
    list(APPEND dependencies ctrlbench_${dependency})
  endforeach()
  if(sources)
    add_library(${target} STATIC ${sources})
    target_link_libraries(${target} PUBLIC ${dependencies}
                                    PRIVATE $<BUILD_INTERFACE:ctrlbench_warnings>)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    if(layer_SDK)
      # Linked into plugins: no GCC "unique" symbols, which would pin a plugin in memory.
      target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
    else()
      target_link_libraries(${target} PUBLIC ctrlbench_features)
    endif()
    add_dependencies(${target} ctrlbench_layer_check)
  else()
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE ${dependencies})
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  # One JSON object per layer for the check: {"name", "paths", "depends"}.
  list(JOIN layer_PATHS "\", \"" paths_json)
  list(JOIN layer_DEPENDS "\", \"" depends_json)
  if(layer_DEPENDS)
    set(depends_json "\"${depends_json}\"")
  endif()
  set_property(GLOBAL APPEND_STRING PROPERTY CTRLBENCH_LAYERS
    "  {\"name\": \"${name}\", \"paths\": [\"${paths_json}\"], \"depends\": [${depends_json}]},\n")
  set_property(GLOBAL APPEND PROPERTY CTRLBENCH_LAYER_TARGETS ${target})
endfunction()

# The layer table for the check, and the check itself as a build step. The stamp depends on
# every source of the layered folders, so an edited include is checked at the next build.
function(ctrlbench_layer_check)
  get_property(layers GLOBAL PROPERTY CTRLBENCH_LAYERS)
  string(REGEX REPLACE ",\n$" "\n" layers "${layers}")
  set(table ${CMAKE_CURRENT_BINARY_DIR}/layers.json)
  file(CONFIGURE OUTPUT ${table} CONTENT "[\n${layers}]\n")
  file(GLOB_RECURSE layered_files CONFIGURE_DEPENDS
    core/*.hpp core/*.cpp controllers/*.hpp controllers/*.cpp plants/*.hpp plants/*.cpp
    scenarios/*.hpp scenarios/*.cpp reports/*.hpp reports/*.cpp tuning/*.hpp tuning/*.cpp
    falsification/*.hpp falsification/*.cpp)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/layers.checked)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CTRLBENCH_PYTHON3} ${PROJECT_SOURCE_DIR}/cmake/check_layers.py
            --layers ${table} --root ${PROJECT_SOURCE_DIR} --stamp ${stamp}
    DEPENDS ${layered_files} ${table} ${PROJECT_SOURCE_DIR}/cmake/check_layers.py
    COMMENT "Checking the layers' includes"
    VERBATIM)
  add_custom_target(ctrlbench_layer_check DEPENDS ${stamp})
endfunction()
