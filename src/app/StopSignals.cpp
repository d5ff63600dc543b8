#include "shearjam/app/StopSignals.hpp"

namespace shearjam::app {
namespace {

volatile std::sig_atomic_t g_received = 0;

extern "C" void onStopSignal(int signal) {
  if (g_received == 0) g_received = signal;
  // signal() is async-signal-safe: the next SIGINT or SIGTERM takes the default action.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

StopSignals::StopSignals() {
  g_received = 0;
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write interrupted by the signal goes on
  sigaction(SIGINT, &action, &previousInt_);
  sigaction(SIGTERM, &action, &previousTerm_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previousInt_, nullptr);
  sigaction(SIGTERM, &previousTerm_, nullptr);
}

int StopSignals::received() { return g_received; }

}  // namespace shearjam::app
