#pragma once
// The Python scripts that draw an experiment's report (experiments/*_report.py) travel with the
// binary, never as a path baked in when it was compiled (a binary would then run whichever
// checkout built it): the build copies them to BUILD/share/game/experiments, `cmake --install`
// to PREFIX/share/game/experiments, and the binary looks beside itself.

#include <filesystem>
#include <string>

namespace game {

// The full path of report script `name` ("mountain_car_report.py") beside the running
// binary; throws InputError naming both places looked in when it is in neither.
std::string find_report_script(const std::string& name);

// Runs /usr/bin/python3 SCRIPT OUT (an argument vector, no shell: any character of OUT is
// safe); throws IoError naming OUT when the script fails.
void draw_report(const std::string& script, const std::filesystem::path& out);

}  // namespace game
