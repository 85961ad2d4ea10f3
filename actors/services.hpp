#pragma once
// Node services: shared objects that module bodies on one node reach by name — the
// simulated body that device glue modules drive, a real driver's handle, and so on.
// Thread-safe registry; the objects themselves must be safe for their users (in
// deterministic mode every body runs on one thread).
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "common/check.hpp"

namespace cog::actors {

class Services {
 public:
  /// Adds or replaces a service.
  template <class T>
  void put(const std::string& name, std::shared_ptr<T> svc) {
    std::lock_guard<std::mutex> g(m_);
    items_[name] = Item{std::static_pointer_cast<void>(svc), typeid(T).name()};
  }
  /// The service, or nullptr when absent. A present service of another type is an
  /// invariant error.
  template <class T>
  std::shared_ptr<T> find(const std::string& name) const {
    std::lock_guard<std::mutex> g(m_);
    auto it = items_.find(name);
    if (it == items_.end()) return nullptr;
    COG_CHECK(it->second.type == typeid(T).name(), "service " << name << " has another type");
    return std::static_pointer_cast<T>(it->second.ptr);
  }
  /// The service; throws cog::InputError naming it when absent.
  template <class T>
  std::shared_ptr<T> get(const std::string& name) const {
    auto p = find<T>(name);
    COG_REQUIRE(p != nullptr, "this node has no service '" << name << "'");
    return p;
  }
  /// Whether a service of any type is there under `name`.
  bool has(const std::string& name) const {
    std::lock_guard<std::mutex> g(m_);
    return items_.count(name) != 0;
  }
  void remove(const std::string& name) {
    std::lock_guard<std::mutex> g(m_);
    items_.erase(name);
  }

 private:
  struct Item {
    std::shared_ptr<void> ptr;
    const char* type;
  };
  mutable std::mutex m_;
  std::map<std::string, Item> items_;
};

}  // namespace cog::actors
