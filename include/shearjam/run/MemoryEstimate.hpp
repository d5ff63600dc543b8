#pragma once
// Whether a run of N particles fits this machine's memory, decided before anything of that size
// is allocated: a run that cannot fit would otherwise be killed by the kernel (or swap for hours)
// after its set-up. The estimate is linear in N, from measured peak resident sizes (README
// "Limits", docs/reliability.md): about 40 kB per particle (N = 500: 28 MB, N = 1000: 48 MB) and
// 8 MB for the program, with a margin of 20 % on the slope.
#include <cstddef>
#include <string>

namespace shearjam::app {

// Bytes a run of `particles` particles is expected to need at its peak.
double estimatedPeakBytes(long long particles);
// This machine's physical memory in bytes (0 if it cannot be read), lowered to the address-space
// limit (ulimit -v) when one is set.
double availableMemoryBytes();
// InputError naming `where` (e.g. "[system] particles"), N, the estimate and the memory when the
// estimate exceeds the memory.
void refuseBeyondMemory(long long particles, const std::string& where);

}  // namespace shearjam::app
