// A test plugin whose ABI key is not the loader's (as a plugin built by another compiler, or
// against another hipbot commit, would have): the loader must refuse it, naming both keys.
#include "blending/plugin.h"

extern "C" __attribute__((visibility("default"))) const char* hipbot_plugin_abi_key() {
  return "hipbot 0.1.0 commit forged; gcc 1.0; libstdc++ 0; Eigen 3.0.0 EIGEN_MAX_ALIGN_BYTES=8";
}
extern "C" __attribute__((visibility("default"))) void hipbot_plugin_register(
    hipbot::blending::PluginRegistrar& registrar) {
  (void)registrar;
}
