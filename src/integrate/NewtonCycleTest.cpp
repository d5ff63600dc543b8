#include "NewtonCycleTest.hpp"

#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <stdexcept>

namespace shearjam::integrate::detail {

namespace {

int cycleAwareTest(SUNNonlinearSolver newton, N_Vector correctionSum, N_Vector correction,
                   realtype tolerance, N_Vector weights, void* data) {
  auto& test = *static_cast<NewtonCycleTest*>(data);
  const int verdict = test.cvodeTest(newton, correctionSum, correction, tolerance, weights, test.cvodeData);
  int iteration = 0;
  SUNNonlinSolGetCurIter(newton, &iteration);
  const Real norm = N_VWrmsNorm(correction, weights);
  const Real previous = test.previous;
  test.previous = norm;
  if (verdict != SUN_NLS_SUCCESS || iteration == 0 || test.maxRate <= 0) return verdict;
  if (norm <= test.roundoff || norm <= test.maxRate * previous) return verdict;
  ++test.rejections;
  return SUN_NLS_CONV_RECVR;
}

}  // namespace

void installNewtonCycleTest(SUNNonlinearSolver newton, NewtonCycleTest& test) {
  if (SUNNonlinSolGetType(newton) != SUNNONLINEARSOLVER_ROOTFIND)
    throw std::logic_error("installNewtonCycleTest: not a Newton solver");
  // The Newton solver's content is public (sunnonlinsol_newton.h); CVODE offers no getter.
  auto* content = static_cast<SUNNonlinearSolverContent_Newton>(newton->content);
  if (!content->CTest) throw std::logic_error("installNewtonCycleTest: CVODE attached no test");
  if (content->CTest == cycleAwareTest) return;  // already in front
  test.cvodeTest = content->CTest;
  test.cvodeData = content->ctest_data;
  if (SUNNonlinSolSetConvTestFn(newton, cycleAwareTest, &test) != SUN_NLS_SUCCESS)
    throw std::logic_error("installNewtonCycleTest: SUNNonlinSolSetConvTestFn failed");
}

}  // namespace shearjam::integrate::detail
