#include "experiments/build_info.h"

#include "hipbot_version.h"  // generated at every build

namespace hipbot::experiments {

std::string build_version() { return HIPBOT_VERSION; }
std::string build_commit() { return HIPBOT_COMMIT; }

}  // namespace hipbot::experiments
