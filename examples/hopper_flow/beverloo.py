#!/usr/bin/env python3
"""Runs the silo decks of make_decks.py with `demfem run` (unless their
results exist), measures each discharge rate W as the slope of the mass the
sink has deleted (removed_mass in glstat.csv) over the steady part of the
discharge, and compares it with Beverloo's law

    W = C rho_b sqrt(g) (D - k d)^(5/2),   C = 0.58, k = 1.4

(Beverloo, Leniger & van de Velde 1961; seed 001), rho_b the bulk density of
the fill, measured from its mass and height. Plots both against D/d to
beverloo.png and prints a table.

Usage: python3 beverloo.py [--demfem PATH] [--out DIR]
(use Debian's /usr/bin/python3, which has matplotlib)
"""
import argparse
import csv
import math
import os
import subprocess

import make_decks

HERE = os.path.dirname(os.path.abspath(__file__))
C_BEVERLOO, K_BEVERLOO, G = 0.58, 1.4, 9.81


def discharge_rate(glstat, t_open, window=(0.1, 0.4)):
    """Least-squares slope of removed_mass over [t_open + window[0], t_open + window[1]]."""
    pts = [(float(r["time"]), float(r["removed_mass"])) for r in csv.DictReader(open(glstat))]
    pts = [(t, m) for t, m in pts if t_open + window[0] <= t <= t_open + window[1]]
    n = len(pts)
    tm = sum(t for t, _ in pts) / n
    mm = sum(m for _, m in pts) / n
    return sum((t - tm) * (m - mm) for t, m in pts) / sum((t - tm) ** 2 for t, _ in pts)


def fill_height(out_dir, t_open):
    try:
        import h5py
    except ImportError:
        return None
    with h5py.File(os.path.join(out_dir, "states.h5"), "r") as f:
        best = None
        for name, g in f["states"].items():
            t = float(g["time"][()])
            if t <= t_open and (best is None or t > best[0]):
                best = (t, name)
        x = f["states"][best[1]]["position"][:]
        r = f["states"][best[1]]["radius"][:]
    z = sorted(x[:, 2] + r)
    # the height below which 98 % of the spheres' tops lie (a few roll on the surface)
    return z[int(0.98 * (len(z) - 1))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--demfem", default=os.path.join(HERE, "..", "..", "build", "apps", "demfem"))
    ap.add_argument("--out", default=os.path.join(HERE, "runs"))
    args = ap.parse_args()
    make_decks.main()
    rows = []
    for ratio in make_decks.RATIOS:
        deck = os.path.join(HERE, f"silo_D{ratio:02d}.k")
        out = os.path.join(args.out, f"D{ratio:02d}")
        if not os.path.exists(os.path.join(out, "summary.json")):
            subprocess.run([args.demfem, "run", deck, "-o", out], check=True)
        glstat = os.path.join(out, "glstat.csv")
        last = list(csv.DictReader(open(glstat)))[-1]
        mass = float(last["injected_mass"])
        h = fill_height(out, make_decks.T_OPEN)
        rho_s = 2500.0
        rho_b = mass / (math.pi * make_decks.R_SILO ** 2 * h) if h else 0.6 * rho_s
        w = discharge_rate(glstat, make_decks.T_OPEN)
        d_o = ratio * make_decks.D_BEAD
        w_bev = C_BEVERLOO * rho_b * math.sqrt(G) * (d_o - K_BEVERLOO * make_decks.D_BEAD) ** 2.5
        rows.append((ratio, d_o, rho_b, w, w_bev))
    # Beverloo's form fitted to demfem's rates: W^(2/5) is linear in D,
    # slope (C rho_b sqrt(g))^(2/5), zero at D = k d.
    rho_b = sum(r[2] for r in rows) / len(rows)
    xs_d = [r[1] for r in rows]
    ys = [r[3] ** 0.4 for r in rows]
    xm, ym = sum(xs_d) / len(xs_d), sum(ys) / len(ys)
    slope = sum((x - xm) * (y - ym) for x, y in zip(xs_d, ys)) / sum((x - xm) ** 2 for x in xs_d)
    c_fit = slope ** 2.5 / (rho_b * math.sqrt(G))
    k_fit = (xm - ym / slope) / make_decks.D_BEAD
    print(" D/d    D [mm]  rho_b [kg/m3]  W demfem [kg/s]  W Beverloo [kg/s]  ratio")
    for ratio, d_o, rho_b, w, w_bev in rows:
        print(f"{ratio:4d} {1e3 * d_o:9.1f} {rho_b:14.0f} {w:16.4f} {w_bev:18.4f} {w / w_bev:6.3f}")
    print(f"fitted to demfem: C = {c_fit:.3f}, k = {k_fit:.2f} (Beverloo's usual C = 0.55-0.65, k = 1.2-2.9)")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot([r[0] for r in rows], [r[3] for r in rows], "o", label="demfem")
    xs = [4.0 + 0.1 * k for k in range(int(10 * (max(make_decks.RATIOS) + 1 - 4)) + 1)]

    def beverloo(x, c, k):
        return c * rho_b * math.sqrt(G) * max((x - k) * make_decks.D_BEAD, 0.0) ** 2.5

    ax.plot(xs, [beverloo(x, C_BEVERLOO, K_BEVERLOO) for x in xs], "-",
            label=f"Beverloo, C = {C_BEVERLOO}, k = {K_BEVERLOO}")
    ax.plot(xs, [beverloo(x, c_fit, k_fit) for x in xs], "--",
            label=f"Beverloo fitted, C = {c_fit:.2f}, k = {k_fit:.2f}")
    ax.set_xlabel("orifice diameter D / bead diameter d")
    ax.set_ylabel("discharge rate W [kg/s]")
    ax.set_title("silo discharge: demfem against Beverloo's law")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    png = os.path.join(HERE, "beverloo.png")
    fig.savefig(png, dpi=120)
    print("wrote", png)


if __name__ == "__main__":
    main()
