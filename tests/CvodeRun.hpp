#pragma once
// Small helpers of the CvodeIntegrator tests (test_cvode_integrator.cpp, test_cvode_newton.cpp).
#include "shearjam/integrate/CvodeIntegrator.hpp"

namespace shearjam::testing {

inline integrate::IntegratorSettings withRtol(Real rtol) {
  integrate::IntegratorSettings s;
  s.rtol = rtol;
  return s;
}

// Steps to tEnd, ignoring roots; returns the number of step() calls.
inline long runTo(integrate::CvodeIntegrator& integrator, Real tEnd) {
  long calls = 0;
  while (integrator.step(tEnd).status != integrate::CvodeIntegrator::StepStatus::StopTime) ++calls;
  return calls + 1;
}

}  // namespace shearjam::testing
