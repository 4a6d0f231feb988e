#!/usr/bin/env bash
# Installs, with apt, the Debian 12 packages that demfem's build and tests need.
# Idempotent and quiet: it does nothing (and prints nothing) when all are present.
# Usage: scripts/install-deps.sh [--bench] [--examples]   (--bench adds the
#        peer codes and the tools the side-by-side benchmark uses; --examples
#        ParaView's pvbatch and a virtual display, for the examples' renders)
set -euo pipefail

# abigail-tools: the C ABI check; python3-numpy and python3-matplotlib: the
# Python example (ctypes) and its plot, run by the tests; clang and its
# runtime libraries: the checking build (sanitizers, libFuzzer) of scripts/check.sh.
packages=(build-essential cmake pkg-config libgtest-dev libhdf5-dev libeigen3-dev libfcl-dev libccd-dev
  abigail-tools python3 python3-numpy python3-matplotlib clang libclang-rt-14-dev)
for arg in "$@"; do
  case "$arg" in
    --bench) packages+=(libbenchmark-dev liggghts lammps python3 time) ;;
    --examples) packages+=(paraview python3-paraview xvfb xauth) ;;
    *) echo "install-deps: unknown option $arg (--bench, --examples)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq >/dev/null
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
