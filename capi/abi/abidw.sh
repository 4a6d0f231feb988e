#!/usr/bin/env bash
# Writes the ABI description of a built libdemfem.so (only what the public
# header exports) to stdout. Used for the baseline and by the ABI test.
# Usage: capi/abi/abidw.sh LIBRARY GENERATED_INCLUDE_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exec abidw --headers-dir "$here/../include" --headers-dir "$2" --drop-private-types --exported-interfaces-only \
  --no-corpus-path --no-comp-dir-path --no-show-locs "$1"
