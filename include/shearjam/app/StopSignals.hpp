#pragma once
// SIGINT and SIGTERM while a run integrates: the first one only sets a flag, which the protocol
// reads after every step (it then stops there and the run writes its summary, README "Outputs");
// the handler also puts the default action back, so that a second signal ends the process at once.
// Every output is written atomically, so that cannot leave a partial file.
#include <csignal>

namespace shearjam::app {

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  ~StopSignals();  // restores the previous ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The first signal received since construction (SIGINT or SIGTERM), 0 if none.
  static int received();

 private:
  struct sigaction previousInt_{}, previousTerm_{};
};

// The usual exit status of a process stopped by `signal`: 128 + its number (130, 143).
inline int exitStatusFor(int signal) { return 128 + signal; }

}  // namespace shearjam::app
