// Agent files (rl/agent_file.h). The input is a file without its last 8 bytes, the FNV-1a
// checksum of everything before them: the target appends the right checksum, so inputs get past
// it to the header and weight parsing (a corrupt checksum alone is refused before any parsing).

#include <string>

#include "fuzz_input.h"
#include "rl/agent_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::uint64_t checksum = game::agent_file_checksum(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  const std::string& path = game::fuzz::write_scratch(bytes);
  game::fuzz::expect_only_project_errors("fuzz_agent_file", [&] { game::load_agent(path); });
  return 0;
}
