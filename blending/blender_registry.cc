#include "blending/blender_registry.h"

#include <algorithm>
#include <stdexcept>

namespace hipbot::blending {

BlenderRegistry& BlenderRegistry::instance() {
  static BlenderRegistry* registry = [] {
    auto* r = new BlenderRegistry();  // never destroyed: blenders may be looked up at exit
    register_builtin_blenders(*r);
    return r;
  }();
  return *registry;
}

void BlenderRegistry::add(std::unique_ptr<BlenderType> type) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& t : types_) {
    if (t->info().name == type->info().name) {
      throw std::invalid_argument("blender registry: '" + type->info().name + "' is already registered");
    }
  }
  types_.push_back(std::move(type));
  std::sort(types_.begin(), types_.end(), [](const auto& a, const auto& b) { return a->info().name < b->info().name; });
}

const BlenderType* BlenderRegistry::find(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& t : types_) {
    if (t->info().name == name) return t.get();
  }
  return nullptr;
}

const BlenderType& BlenderRegistry::get(std::string_view name) const {
  if (const BlenderType* type = find(name)) return *type;
  throw ConfigError("method: unknown blender '" + std::string(name) + "' (known: " + join_names(names(), ", ") + ")");
}

std::vector<const BlenderType*> BlenderRegistry::entries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<const BlenderType*> out;
  for (const auto& t : types_) out.push_back(t.get());
  return out;
}

std::vector<std::string> BlenderRegistry::names() const {
  std::vector<std::string> out;
  for (const BlenderType* t : entries()) out.push_back(t->info().name);
  return out;
}

}  // namespace hipbot::blending
