// What built this binary; filled in by CMake (cmake/build_info.cpp.in).
#pragma once

#include <string>

namespace ctrlbench::build_info {

std::string version();     ///< project version, e.g. "0.2.0"
std::string git_commit();  ///< commit of the source tree at build time, "+dirty" if modified
std::string compiler();    ///< compiler id and version
std::string build_type();  ///< CMAKE_BUILD_TYPE
std::string cxx_flags();   ///< flags of that build type

}  // namespace ctrlbench::build_info
