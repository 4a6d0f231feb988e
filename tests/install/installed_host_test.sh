#!/usr/bin/env bash
# A host program built against the installed library only: installs the
# build tree into a fresh prefix, then builds examples/c/host_coupling.c with
# find_package(demfem) (CMake) and with pkg-config, away from the source and
# build trees, and runs both.
# Usage: installed_host_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1 build=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
# Only the C API is installed: the header pair, the library, the package files.
test -f "$prefix/include/demfem/demfem.h"
test -f "$prefix/include/demfem/demfem_version.h"
test -f "$prefix/lib/cmake/demfem/demfemConfig.cmake"
test -f "$prefix/lib/pkgconfig/demfem.pc"
ls "$prefix"/lib/libdemfem.so.* >/dev/null
# The example is copied out, so nothing of the source tree is on any path.
mkdir -p "$work/host"
cp "$src/examples/c/host_coupling.c" "$src/examples/c/CMakeLists.txt" "$work/host/"

cmake -S "$work/host" -B "$work/host-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/host-build" >/dev/null
LD_LIBRARY_PATH="$prefix/lib" "$work/host-build/host_coupling" "$work/curve-cmake.csv" >"$work/out-cmake.txt"

export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
cc -std=c99 -Wall -Wextra -pedantic -Werror "$work/host/host_coupling.c" $(pkg-config --cflags --libs demfem) -lm \
  -o "$work/host_coupling_pc"
LD_LIBRARY_PATH="$prefix/lib" "$work/host_coupling_pc" "$work/curve-pc.csv" >"$work/out-pc.txt"

# The same program through either build gives the same bits.
cmp "$work/curve-cmake.csv" "$work/curve-pc.csv"
tail -n 1 "$work/out-cmake.txt"
