#pragma once
// Everything one evaluation of the stress-controlled model produces at a state y: the per-pair
// records of its pass over the pairs (geometry, gap functions, direct forces), the assembled forces,
// both velocity solves, the shear rate and the state rates.
#include <Eigen/Core>
#include <vector>

#include "shearjam/dynamics/DirectForces.hpp"
#include "shearjam/physics/Lubrication.hpp"
#include "shearjam/physics/PairGeometry.hpp"

namespace shearjam {

struct Evaluation {
  std::vector<Real> state;      // the y this evaluation belongs to (memo key)
  std::vector<Vec2> position;   // unwrapped centres
  Real strain = 0;
  // Per listed pair, aligned with the pair list: the geometry, the lubrication gap functions (with
  // lubrication only; zero for a pair beyond the cutoff) and the direct terms' force and stresslet.
  std::vector<PairGeometry> pairs;
  std::vector<GapFunctions> gapFunctions;
  DirectForces direct;              // (DirectForces.hpp)
  // F_c: the direct forces and torques assembled (rate independent): the contacts and the optional
  // direct effects (the repulsion, ...).
  Eigen::VectorXd directForce;
  Eigen::VectorXd strainForcing;    // R_FE : E_hat (unit rate)
  Eigen::VectorXd velocityDirect;   // V_c = R^-1 F_c
  Eigen::VectorXd velocityUnitRate; // V_h = R^-1 R_FE:E_hat
  Eigen::VectorXd velocity;         // V = V_c + gdot V_h (non-affine velocity, spin)
  Eigen::VectorXd rates;            // dy/dt

  Real imposedStress = 0;
  Real directStressXY = 0;           // (6 pi / A) sum of W_xy over the direct forces, in sigma0
  Real rateIndependentStressXY = 0;  // sigma_I
  Real unitRateStressXY = 0;         // sigma_P (>= 1: includes the solvent)
  Real shearRate = 0;                // gdot
  Real maxNonaffineVelocity = 0;     // max_i |V_i|

  // Per listed pair, with friction: relative sliding velocity v_t and cone rate.
  std::vector<Real> slidingVelocity, coneRate;
  // With finite mu, per spring slot: its two stick/slip switch functions (ModelEvents), formed by
  // the pass after the solve with the spring rates where the root functions ask; they copy them.
  std::vector<Real> switchFunctions;
  bool switchFunctionsFormed = false;
};

}  // namespace shearjam
