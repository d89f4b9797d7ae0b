#include "experiments/build_info.h"

#include <string>

#include "hipbot_version.h"  // generated at every build

namespace hipbot::experiments {

std::string build_version() { return HIPBOT_VERSION; }
std::string build_commit() { return HIPBOT_COMMIT; }
std::string build_type() { return HIPBOT_BUILD_TYPE; }
std::string build_flags() { return HIPBOT_BUILD_FLAGS; }
std::string build_compiler() {
  std::string library = "unknown C++ library";
#if defined(_LIBCPP_VERSION)
  library = "libc++ " + std::to_string(_LIBCPP_VERSION);
#elif defined(__GLIBCXX__)
  library = "libstdc++ " + std::to_string(__GLIBCXX__);
#endif
  return std::string(HIPBOT_COMPILER) + ", " + library;
}

}  // namespace hipbot::experiments
