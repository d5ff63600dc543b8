#!/usr/bin/env bash
# Newton's convergence coefficient ([integrator] newton_convergence, CVODE's nonlinear convergence
# coefficient) over seeds: bench/setting_ensemble.sh on that key (docs/performance.md, "Newton's
# convergence test"). Usage: bench/newton_convergence.sh [N] [phi] ["coefficients"] ["seeds"]
#   (250 0.77 "0.1 0.01" "1 2 3 4 5 6 7 8"); environment as for setting_ensemble.sh.
exec "$(dirname "$0")/setting_ensemble.sh" integrator.newton_convergence "${3:-0.1 0.01}" "${1:-250}" "${2:-0.77}" \
  "${4:-1 2 3 4 5 6 7 8}"
