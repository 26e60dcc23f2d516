// A name -> factory table, one per component kind (controllers, plants, references, disturbances).
// Built-in components add themselves from static initialisers (CTRLBENCH_REGISTER_* macros); the
// library is linked whole-archive so the linker cannot drop them.
#pragma once

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ctrlbench {

/// The origin of a component registered by a Python class (the Python module's register()).
inline constexpr const char* kPythonOrigin = "python";

template <typename Product>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Product>()>;

  struct Entry {
    std::string name;
    std::string summary;
    /// "built-in", kPythonOrigin, or the path of the library that provided it
    std::string origin;
    Factory factory;
  };

  static Registry& instance() {
    static Registry registry;
    return registry;
  }

  /// Adds a component. A second component under the same name is a programming error.
  void add(Entry entry) {
    if (entries_.count(entry.name) != 0) {
      throw std::logic_error("component registered twice: " + entry.name);
    }
    const std::string name = entry.name;
    entries_.emplace(name, std::move(entry));
  }

  /// Puts `entry` under its name, replacing a component registered there (the Python module
  /// does, when a notebook registers a controller class again).
  void replace(Entry entry) {
    const std::string name = entry.name;
    entries_.insert_or_assign(name, std::move(entry));
  }

  /// Removes the component `name`; false when there is none.
  bool remove(const std::string& name) { return entries_.erase(name) > 0; }

  const Entry* find(const std::string& name) const {
    const auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }

  /// A new, unconfigured instance, or nullptr for an unknown name.
  std::unique_ptr<Product> create(const std::string& name) const {
    const Entry* entry = find(name);
    return entry ? entry->factory() : nullptr;
  }

  /// Registered names in alphabetical order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& [name, entry] : entries_) out.push_back(name);
    return out;
  }

 private:
  Registry() = default;
  std::map<std::string, Entry> entries_;
};

/// A static object whose constructor registers one component.
template <typename Product>
struct Registrar {
  Registrar(std::string name, std::string summary, typename Registry<Product>::Factory factory) {
    Registry<Product>::instance().add(
        {std::move(name), std::move(summary), "built-in", std::move(factory)});
  }
};

}  // namespace ctrlbench

#define CTRLBENCH_DETAIL_CONCAT_INNER(a, b) a##b
#define CTRLBENCH_DETAIL_CONCAT(a, b) CTRLBENCH_DETAIL_CONCAT_INNER(a, b)
// __COUNTER__, not __LINE__: a unity build compiles several registering files as one, and two
// registrations on the same line number of different files must not get the same name.

/// Registers a factory (a callable returning std::unique_ptr<Base>) under `name`.
#define CTRLBENCH_REGISTER_COMPONENT_FACTORY(Base, name, summary, factory)                       \
  namespace {                                                                                    \
  const ::ctrlbench::Registrar<Base> CTRLBENCH_DETAIL_CONCAT(ctrlbench_registrar_, __COUNTER__){ \
      name, summary, factory};                                                                   \
  }

/// Registers `Type` (default-constructible, derived from `Base`) under `name`.
#define CTRLBENCH_REGISTER_COMPONENT(Base, Type, name, summary)                                  \
  namespace {                                                                                    \
  const ::ctrlbench::Registrar<Base> CTRLBENCH_DETAIL_CONCAT(ctrlbench_registrar_, __COUNTER__){ \
      name, summary, []() -> std::unique_ptr<Base> { return std::make_unique<Type>(); }};        \
  }
