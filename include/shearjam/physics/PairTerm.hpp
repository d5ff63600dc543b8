#pragma once
// The interface every effect's term implements (architecture.md, "Effects as terms"). A term is
// the piece of an effect that acts on one listed pair; the model keeps a list of the terms of the
// effects a case switches on (dynamics/ActiveTerms), so an effect that is off is not in the list
// and costs nothing.
//
// Two kinds:
// - a hydrodynamic term (lubrication) enters R, R_FE:E_hat and the velocity stresslets; it keeps its
//   own interface (physics/Lubrication.hpp) and shares only this base;
// - a direct term gives a rate-independent force and torque on the pair, F_c of model.md §5. The loop
//   over pairs and direct terms is written once (dynamics/DirectForces); a direct term only says
//   where it acts, its force, and its derivatives for the Newton matrix.
#include <string_view>

#include <Eigen/Core>

#include "shearjam/physics/PairGeometry.hpp"
#include "shearjam/physics/PairVectors.hpp"

namespace shearjam {

class PairTerm {
 public:
  virtual ~PairTerm() = default;
  // The effect's name, as the case file's [effects] key spells it.
  virtual std::string_view name() const = 0;
  // The reduced gap xi = h / abar up to which the term acts, so that the pair list covers it. A
  // range given as a surface gap in a is divided by the smallest radius (it then covers every pair).
  virtual Real reducedRange(Real smallestRadius) const = 0;
};

// Which part of the stress breakdown a direct term's stresslet belongs to (StressBreakdown): the
// contacts (normal force and tangential spring), or the other direct forces together (the optional
// effects of physics/OptionalEffect.hpp, such as the repulsion), so that a new one needs no new source.
enum class StressSource { Contact, NonContact };
constexpr int kStressSources = 2;

// What a direct term sees of one listed pair: its geometry and, when the pair owns a spring slot,
// the spring (the only pair state; model.md §4).
struct PairState {
  const PairGeometry& geometry;
  Index slot = -1;  // spring slot of the pair, -1 without one
  Real spring = 0;  // s of that slot, 0 without one
};

// The derivatives of a pair's direct force that the Newton matrix keeps (NewtonSystem.hpp). Each
// term adds its part. The force on j is minus the force on i; the torques are T_a = a_a tau for
// a = i, j with one scalar tau (tangential forces only), so one row serves both.
struct PairForceJacobian {
  Eigen::Matrix2d force = Eigen::Matrix2d::Zero();           // d(F on i)/d(r_ij)
  Eigen::RowVector2d torque = Eigen::RowVector2d::Zero();   // d(T_a / a_a)/d(r_ij)
  PairVector bySpring = PairVector::Zero();                  // d(F_i, T_i, F_j, T_j)/ds
};

// A rate-independent pair force. Its stresslet is W = sym(r_ij, F_i) (model.md §5) for every such
// force: the evaluator forms it once per stress source from the source's summed force, so a term
// does not compute it.
class DirectPairTerm : public PairTerm {
 public:
  virtual StressSource stressSource() const = 0;
  // Whether the pair feels the term at all; the loop asks nothing else of a term that does not act.
  virtual bool acts(const PairGeometry& g) const = 0;
  // (F_i, T_i, F_j, T_j) on the pair.
  virtual PairVector force(const PairState& p) const = 0;
  // Add d(force)/d(r_ij) (and d/ds for a term that reads the spring) to J.
  virtual void addJacobian(const PairState& p, PairForceJacobian& J) const = 0;
};

// The (F_i, T_i, F_j, T_j) of a central force F on i (on j it is -F; no torque).
inline PairVector centralPairForce(Vec2 onI) {
  PairVector f;
  f << onI.x, onI.y, 0, -onI.x, -onI.y, 0;
  return f;
}

}  // namespace shearjam
