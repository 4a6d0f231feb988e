#!/usr/bin/env bash
# Only the C API leaves libdemfem.so: every defined dynamic symbol is a
# demfem_ function (besides the version node DEMFEM_<n> of the version
# script), and its SONAME carries the ABI version.
# Usage: symbols_check.sh LIBRARY ABI_VERSION
set -euo pipefail
lib=$1 abi=$2
# nm prints NAME@@VERSION: every symbol must carry the version node too.
raw=$(nm -D --defined-only "$lib" | awk '{print $NF}')
unversioned=$(grep -v -E "@@DEMFEM_$abi\$" <<<"$raw" | grep -v -x "DEMFEM_$abi" || true)
if [[ -n "$unversioned" ]]; then
  echo "exported symbols outside the version node DEMFEM_$abi:" >&2
  echo "$unversioned" >&2
  exit 1
fi
symbols=$(sed 's/@@.*//' <<<"$raw")
count=$(grep -c '^demfem_' <<<"$symbols" || true)
bad=$(grep -v -E '^demfem_[a-z0-9_]+$' <<<"$symbols" | grep -v -x "DEMFEM_$abi" || true)
if [[ -n "$bad" ]]; then
  echo "exported symbols without the demfem_ prefix:" >&2
  echo "$bad" >&2
  exit 1
fi
if (( count < 50 )); then
  echo "only $count demfem_ symbols exported: the C API is not all there" >&2
  exit 1
fi
soname=$(readelf -d "$lib" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
if [[ "$soname" != "libdemfem.so.$abi" ]]; then
  echo "SONAME is '$soname', expected libdemfem.so.$abi" >&2
  exit 1
fi
echo "$count demfem_ symbols, nothing else; SONAME $soname"
