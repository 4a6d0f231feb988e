#!/usr/bin/env bash
# The ABI check: the built library against the baseline capi/abi/libdemfem.abi.
# abidiff's exit code is a bit set: 1 error, 2 usage, 4 a change, 8 an
# incompatible change. Every change not in the baseline fails, so the
# baseline always describes what is released, and none slips in unseen.
# Usage: abi_check.sh SOURCE_DIR LIBRARY GENERATED_INCLUDE_DIR WORK_DIR
set -uo pipefail
src=$1 lib=$2 gen=$3 work=$4
mkdir -p "$work"
if ! "$src/capi/abi/abidw.sh" "$lib" "$gen" >"$work/current.abi"; then
  echo "abidw failed on $lib" >&2
  exit 1
fi
abidiff "$src/capi/abi/libdemfem.abi" "$work/current.abi" >"$work/abidiff.txt" 2>&1
rc=$?
cat "$work/abidiff.txt"
soname=$(grep -o "soname='[^']*'" "$work/current.abi" | head -n 1)
base_soname=$(grep -o "soname='[^']*'" "$src/capi/abi/libdemfem.abi" | head -n 1)
if (( rc & 8 )); then
  if [[ "$soname" != "$base_soname" ]]; then
    echo "ABI break with a new SONAME ($base_soname -> $soname): refresh the baseline with capi/abi/update-baseline.sh in the same commit" >&2
  else
    echo "INCOMPATIBLE ABI change under the same SONAME ($soname): bump DEMFEM_ABI_VERSION and the baseline together" >&2
  fi
  exit 1
fi
if (( rc & 3 )); then
  echo "abidiff could not compare (exit $rc)" >&2
  exit 1
fi
if (( rc & 4 )); then
  # abidiff files a struct reached through a pointer under "change", even
  # when an existing field moved: the report above says which it is.
  echo "ABI change not in the baseline. If it only appends (new functions, new last fields), run" >&2
  echo "capi/abi/update-baseline.sh and commit the baseline; if an existing field, parameter or" >&2
  echo "function changed or went, bump DEMFEM_ABI_VERSION as well, in the same commit." >&2
  exit 1
fi
echo "ABI matches capi/abi/libdemfem.abi ($soname)"
