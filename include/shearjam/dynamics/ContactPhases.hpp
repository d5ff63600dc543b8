#pragma once
// The contact phase of every listed pair at the last accepted state, the changes between accepted
// states (contact onsets, openings, crossings of the engagement ramp's end) and how far a state
// lies outside the phases held (numerics.md, "Located contact events").
//
// While the integrator locates contact events the model evaluates every pair in its held phase
// (PairGeometry::lockedPhase), so the right-hand side is smooth inside a step; a step that carries
// a pair past the edge of its phase is cut back to the crossing, located on the step's
// interpolant, and the integrator restarts there with the new phases.
#include <vector>

#include "shearjam/physics/PairGeometry.hpp"

namespace shearjam {

// Contact events counted between consecutive accepted states (a lower bound without located
// events: a contact that opens and closes inside one step is not seen).
struct ContactEventCounts {
  long onsets = 0;         // Open -> touching
  long openings = 0;       // touching -> Open
  long rampCrossings = 0;  // Engaging <-> Engaged (mu = infinity with an engagement ramp)

  long total() const { return onsets + openings + rampCrossings; }
  ContactEventCounts& operator+=(const ContactEventCounts& o) {
    onsets += o.onsets;
    openings += o.openings;
    rampCrossings += o.rampCrossings;
    return *this;
  }
  friend ContactEventCounts operator+(ContactEventCounts a, const ContactEventCounts& b) { return a += b; }
  friend ContactEventCounts operator-(ContactEventCounts a, const ContactEventCounts& b) {
    a.onsets -= b.onsets;
    a.openings -= b.openings;
    a.rampCrossings -= b.rampCrossings;
    return a;
  }
};

class ContactPhases {
 public:
  // rampWidth: the overlap d_e at which the spring's engagement ends (0: no ramp, phases Open and
  // Engaged only).
  explicit ContactPhases(Real rampWidth = 0) : rampWidth_(rampWidth) {}

  ContactPhase ofGap(Real gap) const;
  // How far a pair with gap h lies past the edges of phase p, in a: <= 0 inside the phase.
  Real excursion(ContactPhase p, Real gap) const;

  // Take the phases of `pairs` (a new pair list or state) without counting.
  void reset(const std::vector<PairGeometry>& pairs);
  // Move to the phases of `pairs` (the same list), counting the changes; true when any changed.
  bool advance(const std::vector<PairGeometry>& pairs);

  const std::vector<ContactPhase>& held() const { return phases_; }
  const ContactEventCounts& counts() const { return counts_; }

 private:
  Real rampWidth_;
  std::vector<ContactPhase> phases_;
  ContactEventCounts counts_;
};

}  // namespace shearjam
