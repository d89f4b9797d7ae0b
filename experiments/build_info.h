#pragma once
// What this binary was built from: hipbot's version and the commit (`git describe --always
// --dirty`) at its last build, refreshed at every build (cmake/HipbotVersion.cmake).

#include <string>

namespace hipbot::experiments {

std::string build_version();
std::string build_commit();  // "unknown" outside a git checkout

}  // namespace hipbot::experiments
