#pragma once
// The Newton matrix of the implicit integrator, sparse and with the stress coupling in
// (numerics.md "Newton solves", architecture.md "The numerical core").
//
// With f_p = R^-1 (F_c + gdot R_FE:E_hat) + gdot u_hat (u_hat: affine velocity per unit rate),
// ds/dt = P dy/dt (P: the sparse rows of the spring laws) and dgamma/dt = gdot, the system
// (I - gamma J) d = b is multiplied through by R on the particle rows, the spring rows are replaced
// by the exact relation d_s - P d = b_s - P b, and gdot's dependence on the state is kept as a
// bordered (dense) last row and column. Neglected: dR/dy, d(R_FE)/dy, dsigma_P/dy. The spring
// rows also carry the geometric part (dP/dy) dy/dt, which is sparse.
//
//   [ R - g gdot R D - g K_p   -g K_s        -(g K_gamma + c) ] [d_p]   [R b_p - c b_gamma           ]
//   [ -P_p                      I (+g/tau)   -P_gamma         ] [d_s] = [b_s - P_p b_p - P_gamma b_g]
//   [ -g dgdot/dp              -g dgdot/ds   1 - g dgdot/dgam ] [d_g]   [b_gamma                     ]
//
// with c = R_FE:E_hat + R u_hat, K = dF_c/dy, D = d u_hat / dy. Solved with KLU; the pattern (all
// listed pairs, explicit zeros included) changes only at a pair-list rebuild.
#include <Eigen/SparseCore>
#include <vector>

#include "shearjam/dynamics/Evaluation.hpp"
#include "shearjam/dynamics/ModelView.hpp"
#include "shearjam/dynamics/StateLayout.hpp"
#include "shearjam/linalg/CscMatrix.hpp"
#include "shearjam/linalg/KluSolver.hpp"
#include "shearjam/physics/TangentialSpring.hpp"

namespace shearjam {

class NewtonSystem {
 public:
  // Linearise the model at evaluation e (the "Jacobian data"; kept until the next call).
  void linearise(const ModelView& model, const Evaluation& e, long patternVersion);
  bool hasLinearisation() const { return linearised_; }
  long patternVersion() const { return patternVersion_; }
  // Build and factorise the Newton matrix for CVODE's gamma.
  void factorize(Real gamma);
  // b -> (I - gamma J)^-1 b, in place.
  void solve(Real* b);

  long factorizations() const { return klu_.factorizations(); }
  // The assembled matrix and its factorisation (for tests and benchmarks).
  const linalg::CscMatrix& matrix() const { return matrix_; }
  const linalg::KluSolver& solver() const { return klu_; }

 private:
  struct ContactBlock {
    int i = 0, j = 0;
    Index slot = -1;
    PairForceJacobian J;  // the acting terms' derivatives of the pair's direct force
    Real ai = 0, aj = 0;
  };
  struct SpringRow {
    int i = -1, j = -1;
    bool followsVelocity = false;  // in contact: ds/dt = row . rates; otherwise relaxing
    RateRow row;
    // d(ds/dt)/d(r_ij) at fixed rates: the turning of t (or n) with the pair, times the relative
    // velocity. Cheap and sparse, so kept (it matters while the suspension flows).
    Eigen::RowVector2d geometric = Eigen::RowVector2d::Zero();
    Real byStrain = 0;  // d r_ij.x_hat / d gamma of the owning pair
  };
  // The steps of linearise.
  void freezeHydrodynamics(const ModelView& model, const Evaluation& e, long patternVersion);
  static ContactBlock contactBlock(const PairGeometry& g, const PairForceJacobian& J, Index slot);
  void addRateGradient(const StateLayout& L, const Evaluation& e, const PairGeometry& g, const ContactBlock& b,
                       Vec2 force, Real rateByStresslet);
  void addForceByStrain(const PairGeometry& g, const ContactBlock& b);
  SpringRow springRow(const TangentialSpringTerm& springs, const ModelView& model, const Evaluation& e, std::size_t k,
                      Index slot) const;

  template <class Emit>
  void emitEntries(Real gamma, Emit&& emit) const;
  void buildPattern();
  std::vector<long> eliminationOrder(const std::vector<int>& particleOrder) const;

  bool linearised_ = false;
  long patternVersion_ = -1;
  Index particles_ = 0, springs_ = 0, n_ = 0;
  Real shearRate_ = 0, relaxationRate_ = 0;
  Eigen::SparseMatrix<Real> R_;
  Eigen::VectorXd c_;               // R_FE:E_hat + R u_hat
  Eigen::VectorXd gradient_;        // d gdot / dy, size n
  Eigen::VectorXd forceByStrain_;   // d F_c / d gamma, size 3N
  std::vector<ContactBlock> contacts_;
  std::vector<SpringRow> springRows_;

  linalg::CscMatrix matrix_;
  std::vector<Index> entryPosition_;  // emitted entry k -> position in matrix_.values
  long builtPatternVersion_ = -2;
  linalg::KluSolver klu_;
};

}  // namespace shearjam
