#pragma once
// What every output starts from, so that a result can be re-run: the versions of shearjam and of
// its libraries, the host, and the process's peak memory.
#include <string>
#include <string_view>

#include "shearjam/io/Json.hpp"

namespace shearjam::app {

io::Json versionsJson();
std::string hostName();
double peakRssMegabytes();
// "fnv1a64:<16 hex digits>" of the resolved case text and the initial configuration's text: what
// ties a checkpoint to its run (two runs that differ in either differ in it).
std::string runHash(std::string_view caseText, std::string_view initialConfiguration);

}  // namespace shearjam::app
