#include "util/memory_budget.h"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

std::uint64_t machine_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) : 0;
}

void refuse_beyond_memory(long double bytes, const std::string& what, const std::string& how, const std::string& remedy) {
  const std::uint64_t memory = machine_memory_bytes();
  if (memory == 0 || bytes <= static_cast<long double>(memory)) return;
  constexpr long double kGiB = 1024.0L * 1024 * 1024;
  throw InputError(fmt::format("{}: about {:.3g} GiB ({}), more than this machine's {:.1f} GiB of memory; {}", what, static_cast<double>(bytes / kGiB),
                               how, static_cast<double>(memory / kGiB), remedy));
}

void check_simulated_hours(double hours, const std::string& option) {
  if (!std::isfinite(hours) || !(hours > 0) || hours > 1e5)
    throw InputError(fmt::format("{} must be a number of simulated hours in (0, 100000], got {}", option, hours));
}

}  // namespace game
