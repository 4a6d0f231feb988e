#!/usr/bin/env bash
# Quick start 2: installs what is missing, builds (Release, with tests) and
# runs the test suite, less the long validations (label `long`: the full
# triaxial series, about 40 minutes on two cores; run them with
# `cd build && ctest -L long -j 2`). CI runs exactly this (.ci/run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DEMFEM_BUILD_DIR:-$root/build}
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" -DDEMFEM_BUILD_TESTS=ON
cd "$build"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 600 -LE long
