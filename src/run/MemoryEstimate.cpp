#include "shearjam/run/MemoryEstimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

#include "shearjam/core/Errors.hpp"

namespace shearjam::app {
namespace {

constexpr double kBytesPerParticle = 1.2 * 40e3;
constexpr double kProgramBytes = 8e6;

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  return text;
}

}  // namespace

double estimatedPeakBytes(long long particles) { return kProgramBytes + kBytesPerParticle * static_cast<double>(particles); }

double availableMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  double bytes = pages > 0 && pageSize > 0 ? static_cast<double>(pages) * static_cast<double>(pageSize) : 0;
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      (bytes == 0 || static_cast<double>(limit.rlim_cur) < bytes))
    bytes = static_cast<double>(limit.rlim_cur);
  return bytes;
}

void refuseBeyondMemory(long long particles, const std::string& where) {
  const double need = estimatedPeakBytes(particles), have = availableMemoryBytes();
  if (have > 0 && need > have)
    throw InputError(where + ": " + std::to_string(particles) + " particles need about " + gigabytes(need) +
                     " of memory (estimate: 48 kB per particle), more than the " + gigabytes(have) +
                     " this machine offers; at most about " +
                     std::to_string(static_cast<long long>((have - kProgramBytes) / kBytesPerParticle)) + " particles fit");
}

}  // namespace shearjam::app
