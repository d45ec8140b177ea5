#include "models/grid.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "models/stacked_mlp.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_text.h"
#include "util/json_integer.h"

namespace game {

void GridSpec::validate(const std::string& origin) const {
  auto fail = [&](const std::string& what) { throw InputError(fmt::format("{}: {}", origin, what)); };
  if (hidden_layers.empty()) fail("hidden_layers: needs at least one shape");
  for (const auto& shape : hidden_layers) {
    // The training and fitness kernels (and the paper's networks) have at least one hidden layer.
    if (shape.empty()) fail("hidden_layers: a shape needs at least one hidden layer, got []");
    if (shape.size() > kMaxHiddenLayers) fail(fmt::format("hidden_layers: {} layers in one shape, at most {}", shape.size(), kMaxHiddenLayers));
    for (int width : shape)
      if (width < 1 || width > 1024) fail(fmt::format("hidden_layers: width {} is outside 1..1024", width));
  }
  if (activations.empty()) fail("activations: needs at least one");
  if (learning_rates.empty()) fail("learning_rates: needs at least one");
  for (double lr : learning_rates)
    if (!(lr > 0 && lr <= 10)) fail(fmt::format("learning_rates: {} is outside (0, 10]", lr));
  if (epochs.empty()) fail("epochs: needs at least one");
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    if (epochs[i] < 1 || epochs[i] > 100000) fail(fmt::format("epochs: {} is outside 1..100000", epochs[i]));
    if (i > 0 && epochs[i] <= epochs[i - 1]) fail("epochs: must be strictly ascending");
  }
  if (batch_size < 1 || batch_size > 1000000) fail(fmt::format("batch_size: {} is outside 1..1000000", batch_size));
  if (max_tuples_per_action < 0) fail(fmt::format("max_tuples_per_action: {} is negative", max_tuples_per_action));
  if (refit_restarts < 1 || refit_restarts > 100) fail(fmt::format("refit_restarts: {} is outside 1..100", refit_restarts));
}

GridSpec grid_from_json(const nlohmann::json& j, const std::string& origin) {
  if (!j.is_object()) throw InputError(fmt::format("{}: a grid is a JSON object", origin));
  GridSpec grid;
  for (const auto& [key, value] : j.items()) {
    try {
      if (key == "hidden_layers") {
        if (!value.is_array()) throw InputError(fmt::format("must be a list of layer shapes, got {}", brief_json(value)));
        grid.hidden_layers.clear();
        for (const auto& shape : value) grid.hidden_layers.push_back(json_integers<int>(shape, "a layer width"));
      } else if (key == "activations") {
        grid.activations.clear();
        for (const auto& name : value.get<std::vector<std::string>>()) grid.activations.push_back(parse_activation(name));
      } else if (key == "learning_rates") {
        grid.learning_rates = value.get<std::vector<double>>();
      } else if (key == "epochs") {
        grid.epochs = json_integers<int>(value, "an epoch count");
      } else if (key == "batch_size") {
        grid.batch_size = json_integer<int>(value, "the batch size");
      } else if (key == "max_tuples_per_action") {
        grid.max_tuples_per_action = json_integer<long>(value, "the tuple cap");
      } else if (key == "refit_restarts") {
        grid.refit_restarts = json_integer<int>(value, "the restart count");
      } else {
        throw InputError(
            fmt::format("{}: unknown key '{}' (known: hidden_layers, activations, learning_rates, epochs, batch_size, "
                        "max_tuples_per_action, refit_restarts)",
                        origin, key));
      }
    } catch (const nlohmann::json::exception&) {
      throw InputError(fmt::format("{}: key '{}' has the wrong type: {}", origin, key, brief_json(value)));
    } catch (const InputError& e) {
      const std::string message = e.what();
      if (message.rfind(origin, 0) == 0) throw;
      throw InputError(fmt::format("{}: key '{}': {}", origin, key, message));
    }
  }
  grid.validate(origin);
  return grid;
}

GridSpec load_grid(const std::string& path) {
  return grid_from_json(read_json_file(path), path);
}

nlohmann::json grid_to_json(const GridSpec& grid) {
  std::vector<std::string> activations;
  for (auto a : grid.activations) activations.emplace_back(activation_name(a));
  return {{"hidden_layers", grid.hidden_layers},   {"activations", activations},
          {"learning_rates", grid.learning_rates}, {"epochs", grid.epochs},
          {"batch_size", grid.batch_size},         {"max_tuples_per_action", grid.max_tuples_per_action},
          {"refit_restarts", grid.refit_restarts}};
}

}  // namespace game
