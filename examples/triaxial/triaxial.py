#!/usr/bin/env python3
"""Builds triaxial.csv of one test from its engine outputs.

  python3 triaxial.py tri_small_100.out --section 5.0328e-5 [--shear-from 0.2] [--cell-kpa 100] [--d 0.9e-3] [--rho 265000]

With --shear-from T (the end of the consolidation, stage 1) the rows start
at T and the strains are measured from there (stage 2, the shear); without
it, from the start of the run.

Columns: time,axial_strain,volumetric_strain,sigma_axial,sigma_radial,
deviator,mean_stress,solid_fraction,coordination,inertial_number
(compression positive, as soil mechanics writes them; strains positive in
compression too), from:
  axial strain        the top platen's centre (rbdout.csv, part 11) against
                      its first position, over the specimen's first height;
  volumetric strain   the volume inside the membrane and platens
                      (volume_1.csv, inner_volume) against the first row's;
  sigma_axial         the spheres' force on the top platen (rcforc.csv,
                      part 11) over the current section, the prepared one
                      (--section) by the area correction A0 (1 - eps_v) /
                      (1 - eps_a);
  sigma_radial        the whole specimen's Love-Weber radial stress: region
                      2's (measure_2.csv, a cylinder 1.5 R wide and 1.5 H
                      tall around the specimen: all its spheres) times that
                      region's volume over the specimen's, section times
                      height;
  solid fraction, coordination   region 1 (the central third);
  inertial number     I = (d eps_a/dt) d sqrt(rho / p), d the mean grain
                      diameter and rho the grains' (scaled) density.
"""
import argparse
import csv
import math
import os

TOP = 11


def rows(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def by_time(rs, pid=None):
    out = {}
    for r in rs:
        if pid is None or int(r["pid" if "pid" in r else "surface"]) == pid:
            out[round(r["time"], 12)] = r
    return out


def nearest(table, t):
    keys = sorted(table)
    best = min(keys, key=lambda k: abs(k - t))
    return table[best]


def region_volume(deck, rid):
    """The volume of the deck's *DEMFEM_MEASURE_REGION `rid` (a cylinder)."""
    lines = [l.strip() for l in open(deck) if not l.startswith("$")]
    for k, l in enumerate(lines):
        if l.upper() == "*DEMFEM_MEASURE_REGION" and int(lines[k + 1].split(",")[0]) == rid:
            x1, y1, z1, x2, y2, z2, r = (float(v) for v in lines[k + 2].split(","))
            return math.pi * r * r * math.dist((x1, y1, z1), (x2, y2, z2))
    raise SystemExit(f"{deck}: no *DEMFEM_MEASURE_REGION {rid}")


def build(out_dir, d, rho, section, t0=0.0):
    """`section`: the specimen's cross-section as prepared (the mould's)."""
    rb = by_time(rows(os.path.join(out_dir, "rbdout.csv")), TOP)
    rc = by_time(rows(os.path.join(out_dir, "rcforc.csv")), TOP)
    vol = by_time(rows(os.path.join(out_dir, "volume_1.csv")))
    whole = by_time(rows(os.path.join(out_dir, "measure_2.csv")))
    centre = by_time(rows(os.path.join(out_dir, "measure_1.csv")))
    deck = out_dir[:-4] + ".k"
    v_region = region_volume(deck, 2)
    times = [t for t in sorted(set(rb) & set(rc) & set(vol)) if t >= t0 - 1e-9]
    z0 = rb[times[0]]["z"]
    v0 = vol[times[0]]["inner_volume"]
    # The height there: the top platen's contact face (half its 1 mm
    # thickness below its disc's mid-plane) above the bottom one's (z = 0, the
    # decks'). rbdout gives the platen's centre of mass, which the band up its
    # side puts 0.01 mm below the disc's mid-plane: 0.02 % of the height.
    h0 = z0 - 0.5e-3
    out = []
    prev = None
    for t in times:
        z, fz, v = rb[t]["z"], rc[t]["fz"], vol[t]["inner_volume"]
        w, c = nearest(whole, t), nearest(centre, t)
        h = h0 - (z0 - z)
        eps_a = (z0 - z) / h0
        eps_v = (v0 - v) / v0
        # The section by the laboratory's area correction: the membrane
        # sinks into the pores between the outer grains as the cell pressure
        # comes on (its inner volume drops by several per cent while the
        # grains barely move), so its volume measures the changes from the
        # start of the shear, not the specimen's size.
        area = section * (1 - eps_v) / (1 - eps_a)
        s_a = fz / area
        # Region 2 holds every sphere: its Love-Weber sum is the specimen's,
        # over the specimen's volume.
        s_r = -0.5 * (w["sxx"] + w["syy"]) * v_region / (area * h)
        p = (s_a + 2 * s_r) / 3
        rate = 0.0 if prev is None or t == prev[0] else (eps_a - prev[1]) / (t - prev[0])
        inertial = abs(rate) * d * math.sqrt(rho / p) if p > 0 else float("nan")
        out.append([t, eps_a, eps_v, s_a, s_r, s_a - s_r, p, c["solid_fraction"], c["coordination"], inertial])
        prev = (t, eps_a)
    path = os.path.join(out_dir, "triaxial.csv")
    with open(path, "w") as f:
        f.write("time,axial_strain,volumetric_strain,sigma_axial,sigma_radial,deviator,mean_stress,"
                "solid_fraction,coordination,inertial_number\n")
        for r in out:
            f.write(",".join(f"{x:.9e}" for x in r) + "\n")
    return path, out


if __name__ == "__main__":
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("out_dir")
    a.add_argument("--section", type=float, required=True, help="the specimen's section as prepared (m^2)")
    a.add_argument("--shear-from", type=float, default=0.0, help="the end of the consolidation (s)")
    a.add_argument("--cell-kpa", type=float, default=100.0)
    a.add_argument("--d", type=float, default=0.9e-3, help="mean grain diameter")
    a.add_argument("--rho", type=float, default=2650.0 * 100, help="grain density (scaled)")
    args = a.parse_args()
    path, out = build(args.out_dir, args.d, args.rho, args.section, args.shear_from)
    last = out[-1]
    print(f"{path}: {len(out)} rows; at the end eps_a {last[1]:.4f}, q {last[5] / 1e3:.1f} kPa, "
          f"sigma_r {last[4] / 1e3:.1f} kPa (cell {args.cell_kpa:g}), eps_v {last[2]:.4f}, I {last[9]:.2e}")
