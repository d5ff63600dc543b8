#pragma once
// Options for the steppers (CvodeIntegrator, ExplicitEulerIntegrator). Defaults follow CVODE's own where CVODE has one; maxSteps does not:
// CVODE's default of 500 steps per call is far too low for this model (numerics.md, "Tolerances").
#include "shearjam/core/ParameterDecl.hpp"
#include "shearjam/core/Types.hpp"

namespace shearjam::integrate {

enum class Method {
  Bdf,           // CVODE, BDF with Newton (the default)
  ExplicitEuler  // forward Euler with a displacement cap per step: the paper's scheme, a baseline
};

struct IntegratorSettings {
  Method method = Method::Bdf;
  // Explicit Euler: the largest displacement per step, in the units of OdeSystem::displacementRate
  // (for the suspension: a). The step is h = maxDisplacement / rate, within maxStep.
  Real maxDisplacement = 1e-3;
  // Relative tolerance; handed to OdeSystem::errorWeights, which owns the absolute part.
  Real rtol = 1e-6;
  // BDF order limit (1..5). Order 2 is as cheap as 5 at rtol >= 1e-5 and more robust on the
  // non-smooth model; order 5 wins at tight tolerances (numerics.md, "Tolerances").
  int maxOrder = 5;
  // Step size bound for the whole run (0: none). OdeSystem::afterStep may tighten it per step.
  Real maxStep = 0;
  // Lower step size bound (0: none).
  Real minStep = 0;
  // Internal steps allowed per CVODE call (<= 0: no limit).
  long maxSteps = 1'000'000;
  // First step after initialize()/restart() (0: CVODE estimates it).
  Real initialStep = 0;
  // Newton iterations per nonlinear solve (CVODE's default 3).
  int maxNonlinearIterations = 3;
  // Nonlinear-solver failures and error-test failures allowed within one step (CVODE's defaults).
  int maxConvergenceFailures = 10;
  int maxErrorTestFailures = 7;
  // Relative change of gamma = h * beta_0 beyond which CVODE refactorises the Newton matrix
  // (CVODE's default 0.3). Between refactorisations CVODE rescales the correction by the gamma
  // ratio, so a larger value trades Newton iterations for factorisations.
  Real deltaGammaMaxSetup = 0.3;
  // Steps between Newton-matrix refactorisations at most (CVODE's default 20).
  long setupFrequency = 20;
};

// The case-file keys this component owns (see docs/case-file.md).
std::vector<ParameterDecl> integratorParameters();

}  // namespace shearjam::integrate
