#!/usr/bin/env bash
# The checking build: everything built with clang under AddressSanitizer
# (leaks included) and UndefinedBehaviorSanitizer, the fuzz targets built
# with libFuzzer, and the suite run on it; CI runs it after scripts/test.sh
# (.ci/run). A sanitizer finding fails the test that ran into it.
#
# Left out here, each for the reason given: the long validation
# NotchedPlate (about 9 minutes under the sanitizers, and the same code as
# the other shell tests), the triaxial series (tests/triaxial: 9 minutes of
# one core in Release) and its consolidation test (10 minutes here, near the
# timeout; the lattice, servo, preparation and measurement tests run the
# same code here in seconds), the geostatic bed and its jacking (55 s of one
# core in Release: the generation, coupling, shape and measurement code they
# run is checked here by the tests of each), the Python example (ctypes cannot load a library
# built with ASan into an interpreter built without it), and the ABI and
# install checks (they compare the Release library's exported symbols).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DEMFEM_CHECK_DIR:-$root/build-check}
jobs=$(nproc 2>/dev/null || echo 2)
"$root/scripts/install-deps.sh"
# -O1 -g: what the sanitizers advise (readable reports; it compiles faster
# than -O2 too).
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDEMFEM_BUILD_TESTS=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DDEMFEM_SANITIZE=ON -DDEMFEM_BUILD_FUZZ=ON >/dev/null
cmake --build "$build" -j "$jobs" 2>&1 | grep -vE '^\[ *[0-9]+%\]|^-- |Consolidate compiler generated dependencies' || true
cd "$build"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --output-on-failure -j "$jobs" --timeout 900 -LE python -E 'NotchedPlate|TriaxialSmall|GeostaticBed|^abi\.|^install\.|^triaxial\.'
