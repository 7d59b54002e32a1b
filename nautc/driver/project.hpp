#pragma once
/// `nautc --emit-project DIR`: a standalone CMake project for one case.
///
/// Needs: the generated source and the runtime directory (nrt/, src/, CMakeLists.txt).
/// Guarantees: DIR holds CASE.cpp, a copy of the runtime (headers, sources, its CMakeLists.txt)
/// under runtime/, and a top CMakeLists.txt, so `cmake -S DIR -B DIR/build && cmake --build
/// DIR/build` builds the executable with no nautc present. Returns an error message or "".
#include <string>

#include "driver/files.hpp"

namespace naut::driver {

struct ProjectOptions {
  std::string case_name;  ///< the executable's name (sanitised to a CMake target name)
  bool native = true;
  std::string opt = "3";
};

std::string emit_project(const std::string& dir, const std::string& source, const Layout& layout,
                         const ProjectOptions& opts);

/// `name` with every character outside [A-Za-z0-9_-] replaced by '_' ("case" if empty).
std::string target_name(const std::string& name);

}  // namespace naut::driver
