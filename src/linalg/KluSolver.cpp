#include "shearjam/linalg/KluSolver.hpp"

#include <klu.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "shearjam/core/Errors.hpp"

namespace shearjam::linalg {

static_assert(std::is_same_v<SuiteSparse_long, long>,
              "CscMatrix stores long indices; the klu_l_* family must take the same type");

namespace {

// After klu_l_refactor the pivot order is the one chosen for older values. If the smallest pivot
// has collapsed relative to the largest (min|U_ii| / max|U_ii| below this), the old order is no
// longer a good one for these values: a solve would lose ~ all of its digits (error ~ eps / ratio,
// 1e-4 relative here), while a fresh factorisation with partial pivoting can pick other pivots.
// The check is O(n) and the fallback is rare, so the threshold errs on the safe side.
constexpr double kMinRefactorPivotRatio = 1e-12;

std::string kluStatusText(int status) {
  switch (status) {
    case KLU_OK: return "ok";
    case KLU_SINGULAR: return "matrix is singular";
    case KLU_OUT_OF_MEMORY: return "out of memory";
    case KLU_INVALID: return "invalid input";
    case KLU_TOO_LARGE: return "integer overflow (matrix too large)";
    default: return "unknown KLU status " + std::to_string(status);
  }
}

[[noreturn]] void throwKluFailure(const char* operation, int status, long n) {
  std::string message = std::string("KLU ") + operation + " failed (n = " + std::to_string(n) +
                        "): " + kluStatusText(status);
  if (status == KLU_SINGULAR) throw RecoverableError(message);  // a smaller step may cure it
  throw NumericalError(message);
}

void checkShape(const CscMatrix& A) {
  if (A.rows != A.cols) throw std::invalid_argument("KluSolver: matrix is not square");
  if (static_cast<long>(A.colPtr.size()) != A.cols + 1 || A.colPtr.front() != 0 ||
      A.colPtr.back() != A.nonZeros() || A.values.size() != A.rowIdx.size())
    throw std::invalid_argument("KluSolver: inconsistent CSC arrays");
}

// KLU's prototypes take non-const pointers but never write through them.
long* mutableIndices(const std::vector<long>& v) { return const_cast<long*>(v.data()); }
double* mutableValues(const std::vector<Real>& v) { return const_cast<double*>(v.data()); }

}  // namespace

struct KluSolver::State {
  klu_l_common common{};
  klu_l_symbolic* symbolic = nullptr;
  klu_l_numeric* numeric = nullptr;

  State() { klu_l_defaults(&common); }
  ~State() {
    freeNumeric();
    if (symbolic) klu_l_free_symbolic(&symbolic, &common);
  }
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  void freeNumeric() {
    if (numeric) klu_l_free_numeric(&numeric, &common);
  }
};

KluSolver::KluSolver() : state_(std::make_unique<State>()) {}
KluSolver::~KluSolver() = default;
KluSolver::KluSolver(KluSolver&& other) noexcept = default;
KluSolver& KluSolver::operator=(KluSolver&& other) noexcept = default;

KluSolver::State& KluSolver::state() const {
  if (!state_) state_ = std::make_unique<State>();
  return *state_;
}

void KluSolver::analyze(const CscMatrix& A) {
  checkShape(A);
  forgetPattern();
  State& s = state();
  if (static_cast<long>(ordering_.size()) == A.cols) {
    s.symbolic = klu_l_analyze_given(A.cols, mutableIndices(A.colPtr), mutableIndices(A.rowIdx), ordering_.data(),
                                     ordering_.data(), &s.common);
  } else {
    s.symbolic = klu_l_analyze(A.cols, mutableIndices(A.colPtr), mutableIndices(A.rowIdx), &s.common);
  }
  if (!s.symbolic) throwKluFailure("analyze", s.common.status, A.cols);
  analysedColPtr_ = A.colPtr;
  analysedRowIdx_ = A.rowIdx;
}

void KluSolver::factor(const CscMatrix& A) {
  checkShape(A);
  if (!state().symbolic) analyze(A);
  checkPattern(A);
  if (!state().numeric || !refactorInPlace(A)) factorFresh(A);
  ++factorizations_;
}

bool KluSolver::refactorInPlace(const CscMatrix& A) {
  State& s = state();
  const bool ok = klu_l_refactor(mutableIndices(A.colPtr), mutableIndices(A.rowIdx),
                                 mutableValues(A.values), s.symbolic, s.numeric, &s.common);
  if (!ok) {
    // A zero pivot on the old order need not be one on a fresh order: retry with pivoting. (The
    // half-refactored Numeric object is freed by factorFresh.)
    if (s.common.status == KLU_SINGULAR) return false;
    throwKluFailure("refactor", s.common.status, A.cols);
  }
  if (!klu_l_rcond(s.symbolic, s.numeric, &s.common)) return false;
  return s.common.rcond >= kMinRefactorPivotRatio;  // also false for NaN
}

void KluSolver::factorFresh(const CscMatrix& A) {
  State& s = state();
  s.freeNumeric();
  s.numeric = klu_l_factor(mutableIndices(A.colPtr), mutableIndices(A.rowIdx),
                           mutableValues(A.values), s.symbolic, &s.common);
  // A singular matrix (KLU's default halt_if_singular) gives NULL with status KLU_SINGULAR in
  // SuiteSparse 5.12; should a Numeric object come back with that status, it is unusable too.
  if (!s.numeric || s.common.status != KLU_OK) {
    const int status = s.numeric ? s.common.status : (s.common.status == KLU_OK ? KLU_INVALID
                                                                                : s.common.status);
    s.freeNumeric();
    throwKluFailure("factor", status, A.cols);
  }
  ++fullFactorizations_;
}

void KluSolver::checkPattern(const CscMatrix& A) const {
  const bool same =
      A.colPtr.size() == analysedColPtr_.size() && A.rowIdx.size() == analysedRowIdx_.size() &&
      std::memcmp(A.colPtr.data(), analysedColPtr_.data(), A.colPtr.size() * sizeof(long)) == 0 &&
      std::memcmp(A.rowIdx.data(), analysedRowIdx_.data(), A.rowIdx.size() * sizeof(long)) == 0;
  if (!same)
    throw std::logic_error(
        "KluSolver: the sparsity pattern changed since analyze(); call forgetPattern() first");
}

void KluSolver::solve(Real* b) const {
  if (!factored()) throw std::logic_error("KluSolver::solve before a successful factor()");
  State& s = state();
  const long n = static_cast<long>(analysedColPtr_.size()) - 1;
  if (!klu_l_solve(s.symbolic, s.numeric, n, 1, b, &s.common))
    throwKluFailure("solve", s.common.status, n);
  ++solves_;
}

void KluSolver::solveTransposed(Real* b) const {
  if (!factored()) throw std::logic_error("KluSolver::solveTransposed before a successful factor()");
  State& s = state();
  const long n = static_cast<long>(analysedColPtr_.size()) - 1;
  if (!klu_l_tsolve(s.symbolic, s.numeric, n, 1, b, &s.common))
    throwKluFailure("tsolve", s.common.status, n);
  ++solves_;
}

bool KluSolver::factored() const { return state_ && state_->numeric; }

void KluSolver::forgetPattern() {
  if (!state_) return;
  state_->freeNumeric();
  if (state_->symbolic) klu_l_free_symbolic(&state_->symbolic, &state_->common);
  analysedColPtr_.clear();
  analysedRowIdx_.clear();
}

Real KluSolver::pivotRatio() const {
  if (!factored()) throw std::logic_error("KluSolver::pivotRatio before a successful factor()");
  State& s = state();
  if (!klu_l_rcond(s.symbolic, s.numeric, &s.common)) return 0;
  return s.common.rcond;
}

long KluSolver::factorNonZeros() const {
  if (!state_ || !state_->numeric) return 0;
  return static_cast<long>(state_->numeric->lnz) + static_cast<long>(state_->numeric->unz);
}

Real KluSolver::factorFlops() const {
  if (!factored()) throw std::logic_error("KluSolver::factorFlops before a successful factor()");
  State& s = state();
  if (!klu_l_flops(s.symbolic, s.numeric, &s.common)) throw std::logic_error("klu_l_flops failed");
  return s.common.flops;
}

}  // namespace shearjam::linalg
