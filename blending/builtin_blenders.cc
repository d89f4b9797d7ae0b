// The built-in blenders, one line each. Registration is explicit: self-registering objects in a
// static library are dropped by the linker when nothing refers to them.
#include "blending/blender_registry.h"
#include "blending/cem_blender.h"
#include "blending/fixed_blender.h"
#include "blending/ot_blender.h"
#ifdef HIPBOT_HAVE_NLOPT
#include "blending/blackbox_blender.h"
#endif

namespace hipbot::blending {

BlenderRegistry& BlenderRegistry::instance() {
  static BlenderRegistry* registry = [] {
    auto* r = new BlenderRegistry();  // never destroyed: blenders may be looked up at exit
    r->add(make_fixed_blender_type());
    r->add(make_ot_blender_type());
    r->add(make_cem_blender_type());
#ifdef HIPBOT_HAVE_NLOPT
    r->add(make_blackbox_blender_type());
#endif
    return r;
  }();
  return *registry;
}

}  // namespace hipbot::blending
