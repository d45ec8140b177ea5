#pragma once
// What a command will hold in memory, estimated before its work and compared with the
// machine's memory: a count typed one digit too long (`--episodes 2000000000`) is refused with
// the estimate up front, instead of growing for minutes and ending in std::bad_alloc.

#include <cstdint>
#include <string>

namespace game {

// Physical memory of this machine, in bytes (0 if unknown: then nothing is refused).
std::uint64_t machine_memory_bytes();

// Throws InputError "WHAT: about X GiB (HOW), more than this machine's Y GiB of memory; REMEDY"
// when `bytes` exceeds the machine's memory.
void refuse_beyond_memory(long double bytes, const std::string& what, const std::string& how, const std::string& remedy);

// A duration in simulated hours as a flag gives it: finite and in (0, 100000].
void check_simulated_hours(double hours, const std::string& option);

}  // namespace game
