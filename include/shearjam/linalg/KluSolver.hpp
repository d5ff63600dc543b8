#pragma once
// RAII wrapper over SuiteSparse KLU (the 64-bit klu_l_* family, matching CscMatrix's long indices).
//
// Life cycle: analyze (symbolic, once per sparsity pattern) -> factor (numeric, every Newton setup)
// -> solve (every Newton iteration). Refactorisation on an unchanged pattern reuses the previous
// pivot order (klu_l_refactor), which is what makes per-step factorisations cheap.
//
// The analysed pattern is remembered and every factor() checks the matrix against it: KLU given a
// different pattern with an old symbolic object returns wrong solutions with success flags
// (numerics.md, "State": residual 3.6, reproduced), so a mismatch throws std::logic_error instead.
#include <memory>
#include <vector>

#include "shearjam/core/Types.hpp"
#include "shearjam/linalg/CscMatrix.hpp"

namespace shearjam::linalg {

class KluSolver {
 public:
  KluSolver();
  ~KluSolver();
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;
  KluSolver(KluSolver&& other) noexcept;
  KluSolver& operator=(KluSolver&& other) noexcept;

  // Symbolic analysis (ordering) of A's pattern; frees any previous symbolic and numeric objects.
  void analyze(const CscMatrix& A);
  // A fill-reducing order for the next analyze (KLU's klu_analyze_given: symmetric permutation,
  // order[k] = column eliminated k-th); empty: KLU's own AMD ordering.
  void setOrdering(std::vector<long> order) { ordering_ = std::move(order); }

  // Numeric factorisation of A. Analyses first if there is no symbolic object; refactors on the old
  // pivot order when a numeric factorisation exists and falls back to a fresh pivoting factorisation
  // when that order has become poor. Throws RecoverableError for a singular matrix, NumericalError
  // for other KLU failures, std::logic_error if A's pattern differs from the analysed one.
  void factor(const CscMatrix& A);

  // In-place solves with the current factorisation (b on entry, x on exit; length = rows).
  void solve(Real* b) const;
  void solveTransposed(Real* b) const;

  bool factored() const;

  // Call after the sparsity pattern changed: the next factor() re-analyses.
  void forgetPattern();

  // Numeric factorisations (refactor or full; a refactor that falls back counts once).
  long factorizations() const { return factorizations_; }
  // Of those, fresh pivoting factorisations (first one, after a pattern change, or a fallback).
  long fullFactorizations() const { return fullFactorizations_; }
  long solves() const { return solves_; }
  // Reciprocal pivot-ratio estimate min|U_ii| / max|U_ii| of the current factorisation.
  Real pivotRatio() const;
  // Entries of L and U in the current factorisation (0 when not factored).
  long factorNonZeros() const;
  // Floating-point operations of the current factorisation, as KLU counts them (klu_l_flops).
  Real factorFlops() const;

 private:
  struct State;  // KLU's common/symbolic/numeric objects; keeps <klu.h> out of this header
  State& state() const;  // created on first use (a moved-from solver is empty but usable)
  void checkPattern(const CscMatrix& A) const;
  void factorFresh(const CscMatrix& A);
  bool refactorInPlace(const CscMatrix& A);

  mutable std::unique_ptr<State> state_;
  std::vector<long> ordering_;
  std::vector<long> analysedColPtr_, analysedRowIdx_;
  long factorizations_ = 0, fullFactorizations_ = 0;
  mutable long solves_ = 0;
};

}  // namespace shearjam::linalg
