#pragma once
// What every output starts from, so that a result can be re-run: the versions of shearjam and of
// its libraries, the host, and the process's peak memory.
#include "shearjam/io/Json.hpp"

namespace shearjam::app {

io::Json versionsJson();
std::string hostName();
double peakRssMegabytes();

}  // namespace shearjam::app
