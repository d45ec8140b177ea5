#include "experiments/runner/report_script.h"

#include <fmt/format.h>

#include "util/child_process.h"
#include "util/errors.h"

namespace game {

namespace fs = std::filesystem;

std::string find_report_script(const std::string& name) {
  const fs::path folder = executable_folder();
  const fs::path built = folder / "share/game/experiments" / name, installed = folder / "../share/game/experiments" / name;
  for (const fs::path& candidate : {built, installed}) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate.lexically_normal().string();
  }
  throw InputError(fmt::format("report script {} is neither in {} nor in {} (the build copies it there: rebuild, or reinstall)", name,
                               built.parent_path().lexically_normal().string(), installed.parent_path().lexically_normal().string()));
}

void draw_report(const std::string& script, const fs::path& out) {
  const ChildResult drawn = run_child({"/usr/bin/python3", script, out.string()});
  if (drawn.status != 0)
    throw IoError(fmt::format("{}: the report could not be drawn (/usr/bin/python3 {} exited with {}; its own message is above)", out.string(),
                              script, drawn.status));
}

}  // namespace game
