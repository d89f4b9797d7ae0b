// The built-in worlds, one line each. Registration is explicit: self-registering objects in a
// static library are dropped by the linker when nothing refers to them.
#include "blending/world.h"
#include "envs/corridor/unit.h"
#include "envs/mema/unit.h"
#include "envs/panda/unit.h"
#include "envs/planar/unit.h"

namespace hipbot::blending {

WorldRegistry& WorldRegistry::instance() {
  static WorldRegistry* registry = [] {
    auto* r = new WorldRegistry();  // never destroyed: worlds may be looked up at exit
    r->add(envs::make_box_world_unit());
    r->add(envs::make_maze_world_unit());
    r->add(envs::make_panda_world_unit());
    r->add(envs::make_mema_world_unit());
    r->add(envs::make_corridor_world_unit());
    return r;
  }();
  return *registry;
}

}  // namespace hipbot::blending
