#!/usr/bin/env python3
"""Plots a series of triaxial tests and fits their failure envelope.

  python3 plots.py full [--dir DIR]     (the runs tri_full_P.out of DIR, default beside this script)

Builds each run's triaxial.csv (triaxial.py, the stage 2 of the shear),
then writes into the same folder:
  triaxial_NAME.png  the deviator q and the volumetric strain against the
                     axial strain, one curve per cell pressure;
  mohr_NAME.png      the Mohr circles at the peak deviator and the fitted
                     Mohr-Coulomb envelope tau = c + sigma tan(phi);
  series_NAME.csv    per test: cell pressure, peak deviator and its axial
                     strain, peak friction angle asin(q / (q + 2 sigma3)),
                     the stress ratio q/p at the end (mean over the last
                     tenth of the strain) and the volumetric strain there;
                     and the envelope's phi and c.
The envelope is the least-squares line sigma1 = Kp sigma3 + b through the
peaks: sin(phi) = (Kp - 1) / (Kp + 1), c = b / (2 sqrt(Kp)).
"""
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def load(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def summarise(rows, cell):
    """The test's peak and end figures; `cell` the cell pressure (Pa)."""
    peak = max(rows, key=lambda r: r["deviator"])
    q = peak["deviator"]
    last = rows[-1]["axial_strain"]
    tail = [r for r in rows if r["axial_strain"] >= 0.9 * last] or rows[-1:]
    ratio = sum(r["deviator"] / r["mean_stress"] for r in tail) / len(tail)
    return {
        "cell_kpa": cell / 1e3,
        "peak_deviator_kpa": q / 1e3,
        "peak_axial_strain": peak["axial_strain"],
        "peak_phi_deg": math.degrees(math.asin(q / (q + 2 * cell))),
        "end_axial_strain": last,
        "end_stress_ratio": ratio,
        "end_volumetric_strain": rows[-1]["volumetric_strain"],
    }


def envelope(sigma3, sigma1):
    """Least-squares sigma1 = Kp sigma3 + b: (phi in degrees, c)."""
    n = len(sigma3)
    mx, my = sum(sigma3) / n, sum(sigma1) / n
    sxx = sum((x - mx) ** 2 for x in sigma3)
    kp = sum((x - mx) * (y - my) for x, y in zip(sigma3, sigma1)) / sxx
    b = my - kp * mx
    return math.degrees(math.asin((kp - 1) / (kp + 1))), b / (2 * math.sqrt(kp))


def plot(name, pressures_kpa, out_dir=HERE):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tests, summaries = [], []
    for kpa in pressures_kpa:
        # Stage 2 (triaxial.py --shear-from): strains from the shear's start.
        shear = load(os.path.join(out_dir, f"tri_{name}_{kpa}.out", "triaxial.csv"))
        tests.append((kpa, shear))
        summaries.append(summarise(shear, kpa * 1e3))

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 7.2), sharex=True)
    for kpa, rows in tests:
        ea = [100 * r["axial_strain"] for r in rows]
        a1.plot(ea, [r["deviator"] / 1e3 for r in rows], label=f"$\\sigma_3$ = {kpa} kPa")
        a2.plot(ea, [100 * r["volumetric_strain"] for r in rows])
    a1.set_ylabel("deviator q (kPa)")
    a1.legend()
    a1.grid(alpha=0.3)
    a2.set_ylabel("volumetric strain (%, compression +)")
    a2.set_xlabel("axial strain (%)")
    a2.grid(alpha=0.3)
    fig.suptitle(f"triaxial compression, {name} specimen")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, f"triaxial_{name}.png"), dpi=120)
    plt.close(fig)

    sigma3 = [s["cell_kpa"] for s in summaries]
    sigma1 = [s["cell_kpa"] + s["peak_deviator_kpa"] for s in summaries]
    phi, c = envelope(sigma3, sigma1)
    fig, ax = plt.subplots(figsize=(7.2, 4.2))
    for s3, s1 in zip(sigma3, sigma1):
        t = [math.pi * k / 100 for k in range(101)]
        centre, radius = (s1 + s3) / 2, (s1 - s3) / 2
        ax.plot([centre + radius * math.cos(a) for a in t], [radius * math.sin(a) for a in t],
                label=f"$\\sigma_3$ = {s3:g} kPa")
    top = max(sigma1) * 1.05
    ax.plot([0, top], [c, c + top * math.tan(math.radians(phi))], "k--",
            label=f"envelope: $\\phi$ = {phi:.1f}°, c = {c:.1f} kPa")
    ax.set_xlim(0, top)
    ax.set_ylim(0, max(sigma1) * 0.6)
    ax.set_aspect("equal")
    ax.set_xlabel("normal stress $\\sigma$ (kPa)")
    ax.set_ylabel("shear stress $\\tau$ (kPa)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, f"mohr_{name}.png"), dpi=120)
    plt.close(fig)

    with open(os.path.join(out_dir, f"series_{name}.csv"), "w") as f:
        keys = list(summaries[0])
        f.write(",".join(keys) + "\n")
        for s in summaries:
            f.write(",".join(f"{s[k]:.6g}" for k in keys) + "\n")
        f.write(f"# envelope: phi {phi:.3f} deg, c {c:.3f} kPa\n")
    return summaries, phi, c


def build_and_plot(c, out_dir=HERE):
    """triaxial.csv of each run of the make_decks.Case `c`, then the plots."""
    import make_decks
    import triaxial
    rho = make_decks.GRAIN_RHO * c.mass_scale
    for kpa in c.pressures:
        triaxial.build(os.path.join(out_dir, f"tri_{c.name}_{kpa}.out"), c.r_min + c.r_max, rho,
                       make_decks.section(c), c.consolidation)
    return plot(c.name, c.pressures, out_dir)


def report(summaries, phi, c):
    for s in summaries:
        print(f"sigma3 {s['cell_kpa']:5.0f} kPa: peak q {s['peak_deviator_kpa']:6.1f} kPa at "
              f"{100 * s['peak_axial_strain']:4.1f} %, phi_peak {s['peak_phi_deg']:.1f} deg; at "
              f"{100 * s['end_axial_strain']:.0f} % q/p {s['end_stress_ratio']:.3f}, "
              f"eps_v {100 * s['end_volumetric_strain']:+.2f} %")
    print(f"envelope: phi {phi:.2f} deg, c {c:.2f} kPa")


if __name__ == "__main__":
    import argparse
    sys.path.insert(0, HERE)
    import make_decks
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("name", choices=["small", "full"])
    a.add_argument("--dir", default=HERE)
    args = a.parse_args()
    report(*build_and_plot(make_decks.SMALL if args.name == "small" else make_decks.FULL, args.dir))
