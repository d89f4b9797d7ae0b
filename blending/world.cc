#include "blending/world.h"

#include <algorithm>
#include <stdexcept>

namespace hipbot::blending {

void WorldRegistry::add(std::unique_ptr<World> world) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& w : worlds_) {
    if (w->info().name == world->info().name) {
      throw std::invalid_argument("world registry: '" + world->info().name + "' is already registered");
    }
  }
  worlds_.push_back(std::move(world));
  std::sort(worlds_.begin(), worlds_.end(), [](const auto& a, const auto& b) { return a->info().name < b->info().name; });
}

const World* WorldRegistry::find(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& w : worlds_) {
    if (w->info().name == name) return w.get();
  }
  return nullptr;
}

const World& WorldRegistry::get(std::string_view name) const {
  if (const World* world = find(name)) return *world;
  throw ConfigError("env: unknown world '" + std::string(name) + "' (known: " + join_names(names(), ", ") + ")");
}

std::vector<const World*> WorldRegistry::entries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<const World*> out;
  for (const auto& w : worlds_) out.push_back(w.get());
  return out;
}

std::vector<std::string> WorldRegistry::names() const {
  std::vector<std::string> out;
  for (const World* w : entries()) out.push_back(w->info().name);
  return out;
}

}  // namespace hipbot::blending
