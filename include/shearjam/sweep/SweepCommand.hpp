#pragma once
// The `shearjam sweep` command: every case of a sweep file on local workers, and the sweep table. Returns the process exit status; bad input throws InputError (exit status 2, reported by main).
#include <string>
#include <vector>

namespace shearjam::app {

int sweepCommand(const std::vector<std::string>& args);

}  // namespace shearjam::app
