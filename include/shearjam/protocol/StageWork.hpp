#pragma once
// What a stage (or a whole run) cost beside what happened in it: the integrator's counters, the
// factorisations of R, and the events that set the step (contact onsets, openings, ramp crossings,
// stick/slip switches). Steps per event is the figure of merit of event handling: an integrator
// that steps over the smooth stretches between events needs about one step per event plus the
// smooth work (docs/performance.md).
#include "shearjam/dynamics/ContactPhases.hpp"
#include "shearjam/integrate/SolverCounters.hpp"

namespace shearjam {

struct StageWork {
  integrate::SolverCounters solver;
  long resistanceFactorizations = 0;  // of R, one per evaluation at a new configuration
  ContactEventCounts contacts;
  long slipSwitches = 0;  // stick-to-slide switches (finite mu)

  long events() const { return contacts.total() + slipSwitches; }
  // Steps per event; 0 when there was none.
  double stepsPerEvent() const { return events() > 0 ? static_cast<double>(solver.steps) / events() : 0.0; }
};

// a - b for counters that only grow (the work of a stage: the run's totals at its end minus at its start).
StageWork workSince(const StageWork& now, const StageWork& before);

}  // namespace shearjam
