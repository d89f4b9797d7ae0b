// A test plugin with an ABI key and no registration function.
#include "blending/plugin.h"

extern "C" __attribute__((visibility("default"))) const char* hipbot_plugin_abi_key() {
  return HIPBOT_PLUGIN_ABI_KEY;
}
