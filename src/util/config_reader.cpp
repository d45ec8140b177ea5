#include "util/config_reader.h"

#include <algorithm>

#include <fmt/ranges.h>

namespace game {

ConfigReader::ConfigReader(const nlohmann::json& config, std::string origin, std::string prefix)
    : config_(config), origin_(std::move(origin)), prefix_(std::move(prefix)) {
  if (!config_.is_object()) {
    if (prefix_.empty()) throw InputError(fmt::format("{}: the config is a JSON object, got {}", origin_, brief_json(config_)));
    throw InputError(fmt::format("{}: '{}' must be a JSON object, got {}", origin_, prefix_.substr(0, prefix_.size() - 1), brief_json(config_)));
  }
}

const nlohmann::json& ConfigReader::raw(const std::string& key) {
  static const nlohmann::json absent;
  known_.insert(key);
  const auto found = config_.find(key);
  return found == config_.end() ? absent : *found;
}

void ConfigReader::read(const std::string& key, bool& out) {
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return;
  if (!v.is_boolean()) fail(key, fmt::format("must be true or false, got {}", brief_json(v)));
  out = v.get<bool>();
}

void ConfigReader::read(const std::string& key, std::string& out, const std::set<std::string>& allowed) {
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return;
  if (!v.is_string() || (!allowed.empty() && !allowed.count(v.get<std::string>())))
    fail(key, fmt::format("must be one of {}, got {}", fmt::join(allowed, ", "), brief_json(v)));
  out = v.get<std::string>();
}

void ConfigReader::read(const std::string& key, std::vector<double>& out, double min, double max) {
  const nlohmann::json& v = raw(key);
  if (v.is_null()) return;
  const auto bad = [&](const nlohmann::json& x) {
    return !x.is_number() || !std::isfinite(x.get<double>()) || x.get<double>() < min || x.get<double>() > max;
  };
  if (!v.is_array() || std::any_of(v.begin(), v.end(), bad))
    fail(key, fmt::format("must be a list of numbers in [{}, {}], got {}", min, max, brief_json(v)));
  out = v.get<std::vector<double>>();
}

void ConfigReader::refuse_unknown() const {
  for (const auto& [key, value] : config_.items())
    if (!known_.count(key))
      throw InputError(known_.empty() ? fmt::format("{}: unknown key '{}{}' (it takes none)", origin_, prefix_, key)
                                      : fmt::format("{}: unknown key '{}{}' (known: {})", origin_, prefix_, key, fmt::join(known_, ", ")));
}

void ConfigReader::fail(const std::string& key, const std::string& what) const {
  throw InputError(fmt::format("{}: '{}{}' {}", origin_, prefix_, key, what));
}

}  // namespace game
