#include "game/file_options.h"

#include "util/atomic_file.h"
#include "util/errors.h"

namespace game::cli {

void check_file_options(const std::vector<NamedFile>& inputs, const std::vector<NamedFile>& outputs) {
  for (const NamedFile& out : outputs) {
    if (out.path.empty()) continue;
    try {
      check_output_file(out.path);
    } catch (const IoError& e) {
      throw IoError(out.option + ": " + e.what());
    }
  }
  refuse_clashing_files(inputs, outputs);
}

}  // namespace game::cli
