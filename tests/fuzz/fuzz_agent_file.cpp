// Agent files (rl/agent_file.h). The input is a file without its last 8 bytes, the FNV-1a
// checksum of everything before them: the target appends the right checksum, so inputs get past
// it to the header and weight parsing (a corrupt checksum alone is refused before any parsing).

#include <cstring>
#include <string>

#include "fuzz_input.h"
#include "rl/agent_file.h"

namespace {

// The agent file format's checksum (rl/agent_file.cpp, DESIGN.md): FNV-1a over the body.
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::uint64_t checksum = fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  const std::string& path = game::fuzz::write_scratch(bytes);
  game::fuzz::expect_only_project_errors("fuzz_agent_file", [&] { game::load_agent(path); });
  return 0;
}
