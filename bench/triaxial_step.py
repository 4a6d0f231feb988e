#!/usr/bin/env python3
"""The coupled triaxial step against the DEM step of the same packing.

  python3 bench/triaxial_step.py [--case full|small] [--steps 1000] [--demfem build/apps/demfem]

Needs the specimen the example prepares (examples/triaxial/prep_NAME.out/
specimen.k: `python3 examples/triaxial/run_series.py`, or `demfem run
prep_NAME.k` there). Runs the example's test deck at 100 kPa (spheres,
membrane, platens, servo, cell pressure, measurement regions and volume),
its first `steps` steps (stage 1), twice, and prints the step's cost per
sphere and its phases from summary.json (`seconds_dem`, `seconds_fe`,
`seconds_coupling`: world::World::phase_seconds). The DEM phase is the
DEM-only step of the same packing (the same spheres, contacts and
neighbour lists: the spheres' own step, before the FE parts and the
couplings act); a DEM-only deck cannot hold that packing (without the
membrane the prepared specimen springs apart: 26 291 contacts fell to 98 in
1000 steps). The ratio is the whole step over the DEM phase.
docs/performance.md keeps the figures.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLE = os.path.join(ROOT, "examples", "triaxial")
sys.path.insert(0, EXAMPLE)
import make_decks  # noqa: E402


def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("--case", choices=["full", "small"], default="full")
    a.add_argument("--steps", type=int, default=1000)
    a.add_argument("--demfem", default=os.path.join(ROOT, "build", "apps", "demfem"))
    args = a.parse_args()
    c = make_decks.FULL if args.case == "full" else make_decks.SMALL
    specimen = os.path.join(EXAMPLE, f"prep_{c.name}.out", "specimen.k")
    if not os.path.exists(specimen):
        raise SystemExit(f"{specimen}: prepare the specimen first (examples/triaxial/run_series.py)")
    work = tempfile.mkdtemp(prefix="demfem_triaxial_bench_")
    make_decks.OUT = work
    make_decks.test_deck(c, 100)
    coupled = open(os.path.join(work, f"tri_{c.name}_100.k")).read()
    os.makedirs(os.path.join(work, f"prep_{c.name}.out"), exist_ok=True)
    with open(os.path.join(work, f"prep_{c.name}.out", "specimen.k"), "w") as f:
        f.write(open(specimen).read())
    # The coupled run's automatic step (a run of one step), fixed for both (DTINIT).
    one = re.sub(r"\*CONTROL_TERMINATION\n\$   ENDTIM\n[^\n]+", "*CONTROL_TERMINATION\n1e-4", coupled)
    with open(os.path.join(work, "probe.k"), "w") as f:
        f.write(one)
    subprocess.run([args.demfem, "run", "probe.k", "-q"], cwd=work, check=True, capture_output=True)
    dt = json.load(open(os.path.join(work, "probe.out", "summary.json")))["dt"]
    end = args.steps * dt
    coupled = re.sub(r"\*CONTROL_TERMINATION\n\$   ENDTIM\n[^\n]+", f"*CONTROL_TERMINATION\n{end:.9g},", coupled)
    with open(os.path.join(work, "coupled.k"), "w") as f:
        f.write(coupled)
    runs = []
    for _ in range(2):
        subprocess.run([args.demfem, "run", "coupled.k", "-q"], cwd=work, check=True, capture_output=True)
        runs.append(json.load(open(os.path.join(work, "coupled.out", "summary.json"))))
    best = min(runs, key=lambda r: r["wall_seconds"])
    per = 1e9 / (best["steps"] * best["particles"])  # ns per sphere-step
    print(f"{c.name}: {c.n} spheres, {best['steps']} steps of dt {best['dt']:.4g} s (decks in {work})")
    print(f"  whole step   {best['wall_seconds'] * per:7.1f} ns per sphere "
          f"({best['particle_steps_per_second']:.3e} particle-steps/s; runs "
          f"{', '.join('%.2f' % r['wall_seconds'] for r in runs)} s)")
    for key, name in (("seconds_dem", "DEM"), ("seconds_fe", "FE"), ("seconds_coupling", "coupling")):
        print(f"  {name:11s}  {best[key] * per:7.1f} ns per sphere ({100 * best[key] / best['wall_seconds']:4.1f} %)")
    print(f"  whole step / DEM step: {best['wall_seconds'] / best['seconds_dem']:.2f}")


if __name__ == "__main__":
    main()
