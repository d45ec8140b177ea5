#pragma once
// Things made by name (searchers, transfer methods): the built-in entries in the order they
// are listed, then any a test or plug-in registers. One registry per kind of thing.

#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "util/errors.h"

namespace game {

template <class Factory>
class NameRegistry {
 public:
  // `kind` names the things in messages ("algorithm", "transfer method").
  NameRegistry(std::string kind, std::vector<std::pair<std::string, Factory>> built_in) : kind_(std::move(kind)), entries_(std::move(built_in)) {}

  // A name registered twice is a ProgrammingError.
  void add(const std::string& name, Factory factory) {
    for (const auto& [known, f] : entries_)
      if (known == name) throw ProgrammingError(fmt::format("{} '{}' is registered twice", kind_, name));
    entries_.emplace_back(name, std::move(factory));
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, factory] : entries_) out.push_back(name);
    return out;
  }

  // Throws InputError naming the unknown name and the known ones.
  const Factory& find(const std::string& name) const {
    for (const auto& [known, factory] : entries_)
      if (known == name) return factory;
    throw InputError(fmt::format("unknown {} '{}' (known: {})", kind_, name, fmt::join(names(), ", ")));
  }

 private:
  std::string kind_;
  std::vector<std::pair<std::string, Factory>> entries_;
};

}  // namespace game
