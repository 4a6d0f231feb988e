#!/usr/bin/env bash
# Side-by-side benchmark: the settle and dense cases in demfem, LAMMPS and
# LIGGGHTS on the same machine, one core each, in one run. Prints
# particle-steps per second per core for each code, the ratios, and the peak
# memory per particle.
#
#   bench/run_peers.sh [SIZES...]      SIZES from 1e4 1e5 1e6 (default: 1e4 1e5)
#   CASES="settle dense" bench/run_peers.sh 1e5
#   CASES=hopper bench/run_peers.sh 2e4 1e5
#                                      the hopper of ../shared/peers/hopper/make_hopper.py
#                                      (30 000 steps): demfem and LIGGGHTS only, both
#                                      reading hopper.stl (bench/hopper_stl_deck.py); the rate counts the spheres at the
#                                      start (N x steps / loop seconds) for both, and the
#                                      spheres left at the end are compared
#   DEMFEM_BEFORE=/path/to/old/demfem bench/run_peers.sh 1e5
#                                      also runs an older build in the same run
#                                      (its rate and ratios in the "before" columns)
#
# Needs scripts/install-deps.sh --bench (liggghts, lammps, python3, time) and
# a Release build in build/ (scripts/build.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
demfem=${DEMFEM:-$root/build/apps/demfem}
before=${DEMFEM_BEFORE:-}
work=${BENCH_WORK:-$(mktemp -d /tmp/demfem-bench.XXXXXX)}
sizes=("$@")
[[ ${#sizes[@]} -eq 0 ]] && sizes=(1e4 1e5)
cases=${CASES:-settle dense}
export OMP_NUM_THREADS=1

lattice() {  # case size -> "nx ny nz nsteps"
  case "$1:$2" in
    settle:1e4) echo "20 20 25 2000" ;;
    settle:1e5) echo "50 80 25 2000" ;;
    settle:1e6) echo "200 200 25 2000" ;;
    dense:1e4) echo "10 10 25 500" ;;
    dense:1e5) echo "25 25 40 500" ;;
    dense:1e6) echo "50 50 100 500" ;;
    *) echo "unknown size $2" >&2; exit 2 ;;
  esac
}

peak_kb() { awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$1"; }
loop_rate() {  # LAMMPS/LIGGGHTS log -> particle-steps/s
  awk '/^Loop time of/ {for (i = 1; i <= NF; i++) {if ($i == "of") t = $(i+1); if ($i == "steps") s = $(i-1); if ($i == "atoms" || $i == "atoms,") n = $(i-1)}} END {printf "%.4e", n * s / t}' "$1"
}

rate_of() { python3 -c "import json,sys; print('%.4e' % json.load(open(sys.argv[1]))['particle_steps_per_second'])" "$1"; }
printf "%-7s %9s %12s %12s %12s %9s %9s %10s %10s %10s" case N demfem LAMMPS LIGGGHTS "vs LAMMPS" "vs LIGG." "B/p demfem" "B/p LAMMPS" "B/p LIGG."
[[ -n "$before" ]] && printf " %12s %9s %9s" before "vs LAMMPS" "vs LIGG."
printf "\n"
hopper() {  # size: the hopper benchmark, demfem against LIGGGHTS
  local size=$1 steps=${HOPPER_STEPS:-30000} d="$work/hopper-$1"
  mkdir -p "$d"
  python3 "$root/../shared/peers/hopper/make_hopper.py" "$size" "$steps" "$d" >/dev/null
  python3 "$root/bench/hopper_stl_deck.py" "$d"  # demfem reads the same hopper.stl
  /usr/bin/time -v "$demfem" run "$d/hopper_stl.k" -o "$d/demfem" -q >"$d/demfem.log" 2>"$d/demfem.time"
  # LIGGGHTS 3.8 crashes reading an STL with -screen none: the screen goes to a file.
  (cd "$d" && /usr/bin/time -v liggghts -in in.hopper -log liggghts.log -screen liggghts.screen 2>liggghts.time)
  python3 - "$d" "$steps" <<'PY'
import json, re, sys
d, steps = sys.argv[1], int(sys.argv[2])
s = json.load(open(d + "/demfem/summary.json"))
n0 = int(re.search(r"(\d+) atoms", open(d + "/atoms.data").read()).group(1))
log = open(d + "/liggghts.log").read()
loop = float(re.search(r"Loop time of ([0-9.eE+-]+)", log).group(1))
rows = [l.split() for l in log.splitlines() if re.match(r"^\s*\d+\s+\d+\s+[0-9.eE+-]+\s*$", l)]
left_lig = int(rows[-1][1])
dem = n0 * steps / s["wall_seconds"]
lig = n0 * steps / loop
print("%-7s %9d %12.3e %12s %12.3e %9s %9.2f   left: demfem %d, LIGGGHTS %d (%+.1f %%)" % (
    "hopper", n0, dem, "-", lig, "-", dem / lig, s["particles"], left_lig,
    100.0 * (s["particles"] - left_lig) / max(left_lig, 1)))
PY
}

for c in $cases; do
  for size in "${sizes[@]}"; do
    if [[ $c == hopper ]]; then
      hopper "$size"
      continue
    fi
    read -r nx ny nz nsteps < <(lattice "$c" "$size")
    d="$work/$c-$size"
    mkdir -p "$d"
    python3 "$root/bench/make_deck.py" "$c" "$nx" "$ny" "$nz" "$nsteps" "$d/$c.k"
    /usr/bin/time -v "$demfem" run "$d/$c.k" -o "$d/demfem" >"$d/demfem.log" 2>"$d/demfem.time"
    dem=$(rate_of "$d/demfem/summary.json")
    n=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['particles'])" "$d/demfem/summary.json")
    old=0
    if [[ -n "$before" ]]; then
      "$before" run "$d/$c.k" -o "$d/before" >"$d/before.log" 2>&1
      old=$(rate_of "$d/before/summary.json")
    fi
    /usr/bin/time -v lmp -in "$root/bench/peers/lammps/in.$c" -var nx "$nx" -var ny "$ny" -var nz "$nz" \
      -var nsteps "$nsteps" -log "$d/lammps.log" -screen none 2>"$d/lammps.time"
    /usr/bin/time -v liggghts -in "$root/bench/peers/liggghts/in.$c" -var nx "$nx" -var ny "$ny" -var nz "$nz" \
      -var nsteps "$nsteps" -log "$d/liggghts.log" -screen none 2>"$d/liggghts.time"
    lmp_rate=$(loop_rate "$d/lammps.log")
    lig_rate=$(loop_rate "$d/liggghts.log")
    awk -v c="$c" -v n="$n" -v a="$dem" -v b="$lmp_rate" -v g="$lig_rate" \
        -v ma="$(peak_kb "$d/demfem.time")" -v mb="$(peak_kb "$d/lammps.time")" -v mg="$(peak_kb "$d/liggghts.time")" \
        -v o="$old" \
      'BEGIN {printf "%-7s %9d %12.3e %12.3e %12.3e %9.2f %9.2f %10.0f %10.0f %10.0f", c, n, a, b, g, a / b, a / g, ma * 1024 / n, mb * 1024 / n, mg * 1024 / n;
              if (o > 0) printf " %12.3e %9.2f %9.2f", o, o / b, o / g; printf "\n"}'
  done
done
echo "(particle-steps per second on one core, stepping loop only; B/p: peak resident bytes per particle; logs in $work)"
