#!/usr/bin/env bash
# Rewrites capi/abi/libdemfem.abi from a build. Run it (and commit the
# result) when the C API changes on purpose: after appending functions or
# struct fields (compatible), or together with a bump of DEMFEM_ABI_VERSION
# in CMakeLists.txt (an incompatible change).
# Usage: capi/abi/update-baseline.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
"$here/abidw.sh" "$build/capi/libdemfem.so" "$build/capi/include" >"$here/libdemfem.abi"
echo "wrote $here/libdemfem.abi"
