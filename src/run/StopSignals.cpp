#include "shearjam/run/StopSignals.hpp"

#include <time.h>

namespace shearjam::app {
namespace {

volatile std::sig_atomic_t g_received = 0;
// When the first signal came (CLOCK_MONOTONIC, which clock_gettime reads async-signal-safely).
volatile long g_firstSeconds = 0, g_firstNanoseconds = 0;

long nanosecondsSinceFirst() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (now.tv_sec - g_firstSeconds) * 1000000000L + (now.tv_nsec - g_firstNanoseconds);
}

extern "C" void onStopSignal(int signal);

void install(int signal, struct sigaction* previous) {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  for (int s : StopSignals::kSignals) sigaddset(&action.sa_mask, s);  // one handler at a time
  action.sa_flags = SA_RESTART;  // a write interrupted by the signal goes on
  sigaction(signal, &action, previous);
}

// (METIS, which puts its own SIGTERM handler in while it runs, is kept out by linalg's
// MetisSignalShield.)
extern "C" void onStopSignal(int signal) {
  if (g_received == 0) {
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    g_firstSeconds = now.tv_sec;
    g_firstNanoseconds = now.tv_nsec;
    g_received = signal;
    return;
  }
  // A repeat within the window is the same request. A later Ctrl-C or SIGTERM is a second
  // request: the default action, at once (the signal is blocked inside its handler, so the raise
  // is delivered when the handler returns). A later SIGHUP or SIGXCPU changes nothing.
  if (nanosecondsSinceFirst() < StopSignals::kRepeatWindowNanoseconds) return;
  if (signal == SIGINT || signal == SIGTERM) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

StopSignals::StopSignals() {
  g_received = 0;
  for (std::size_t k = 0; k < std::size(kSignals); ++k) install(kSignals[k], &previous_[k]);
}

StopSignals::~StopSignals() {
  if (g_received != 0) return;
  for (std::size_t k = 0; k < std::size(kSignals); ++k) sigaction(kSignals[k], &previous_[k], nullptr);
}

int StopSignals::received() { return g_received; }

const char* stopSignalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGXCPU: return "SIGXCPU";
    default: return "a signal";
  }
}

}  // namespace shearjam::app
