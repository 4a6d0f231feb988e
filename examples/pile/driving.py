#!/usr/bin/python3
"""Runs drive_small.k of make_decks.py (a pile jacked 10 mm into the bed, then
driven by blows of a ram through a compression-only cushion) and writes its
driving record and plots.

    /usr/bin/python3 driving.py [--demfem PATH] [--no-run]

drive_small.json (from make_decks.py) gives the ram's mass, drop height and
cushion, and the lift windows; the results: deforc.csv (the cushion's four
springs: the head force is minus their sum), rbdout.csv (the tip, part 5,
and the ram, part 7). Writes drive_small_record.csv (blow, time, impact
speed, peak head force, set, tip depth, energy delivered) and
drive_small_blows.png: the first blow's head force against time beside the
ram-on-cushion solutions for a pile that does not move and one that is free,
and the tip's depth against the blow count (the driving record).
"""
import argparse
import csv
import json
import math
import subprocess
import sys
from pathlib import Path

TIP, RAM = 5, 7
HALF_TIP = 0.006


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    here = Path(__file__).resolve().parent
    ap = argparse.ArgumentParser()
    ap.add_argument("--demfem", default=str(here.parent.parent / "build" / "apps" / "demfem"))
    ap.add_argument("--no-run", action="store_true", help="analyse the results already in drive_small.out/")
    a = ap.parse_args()
    deck = here / "drive_small.k"
    out = here / "drive_small.out"
    spec = json.loads((here / "drive_small.json").read_text())
    if not a.no_run:
        subprocess.run([a.demfem, "run", str(deck), "-o", str(out)], check=True)
    head = {}  # the cushion's compression force, sum of its springs
    for r in rows(out / "deforc.csv"):
        t = float(r["time"])
        head[t] = head.get(t, 0.0) - float(r["force"])
    tip, ram_v = {}, {}
    for r in rows(out / "rbdout.csv"):
        t, pid = float(r["time"]), int(r["pid"])
        if pid == TIP:
            tip[t] = float(r["z"]) - HALF_TIP
        elif pid == RAM:
            ram_v[t] = float(r["vz"])
    times = sorted(t for t in head if t in tip and t in ram_v)
    mass, k, height = spec["ram"], spec["cushion"], spec["height"]
    lifts = spec["lifts"]
    record = []
    for b, t0 in enumerate(lifts):
        t1 = lifts[b + 1] if b + 1 < len(lifts) else spec["end"]
        window = [t for t in times if t0 <= t < t1]
        if not window:
            continue
        peak = max(head[t] for t in window)
        impact = min(ram_v[t] for t in window)  # the fastest fall, just before the blow
        record.append({"blow": b + 1, "time": t0, "impact_speed": -impact, "peak_force": peak,
                       "tip_before": tip[window[0]], "tip_after": tip[window[-1]],
                       "energy": 0.5 * mass * impact * impact})
    if not record:
        sys.exit("no blow in the results")
    start = record[0]["tip_before"]
    with open(here / "drive_small_record.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["blow", "time", "impact_speed", "peak_head_force", "set", "tip_depth_below_start", "energy"])
        for r in record:
            w.writerow([r["blow"], f"{r['time']:.4f}", f"{r['impact_speed']:.4f}", f"{r['peak_force']:.4g}",
                        f"{r['tip_before'] - r['tip_after']:.4e}", f"{start - r['tip_after']:.4e}",
                        f"{r['energy']:.4e}"])

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.2))
    # The first blow: from the cushion's first compression.
    first = record[0]
    window = [t for t in times if lifts[0] <= t < (lifts[1] if len(lifts) > 1 else spec["end"])]
    # The impact: the cushion loaded past 5 % of the blow's peak after the
    # lift (the ram resting on it before carries its weight, Mg).
    t_hit = next(t for t in window if t > lifts[0] + spec["fall"] * 0.5 and head[t] > 0.05 * first["peak_force"])
    v0 = first["impact_speed"]
    shown = [t for t in window if t_hit - 2e-4 <= t <= t_hit + 3e-3]
    ax1.plot([1e3 * (t - t_hit) for t in shown], [head[t] for t in shown], "o-", ms=3, label="head force (deforc)")
    pile_mass = spec["pile_mass"]
    # Ram on cushion: F = v0 sqrt(k m) sin(t sqrt(k / m)), m the ram's mass on
    # a pile that does not move, or m* = M m_p / (M + m_p) on a free pile.
    for label, m_eff in (("ram on a pile that does not move", mass),
                         ("ram on a free pile", mass * pile_mass / (mass + pile_mass))):
        w0 = math.sqrt(k / m_eff)
        ts = [i * (math.pi / w0) / 50 for i in range(51)]
        ax1.plot([1e3 * t for t in ts], [v0 * math.sqrt(k * m_eff) * math.sin(w0 * t) for t in ts], "--", label=label)
    ax1.set_xlabel("time from impact [ms]")
    ax1.set_ylabel("head force [N]")
    ax1.set_title(f"blow 1: {mass * 1000:.0f} g at {v0:.3f} m/s, cushion {k:.3g} N/m")
    ax1.legend(fontsize="small")
    ax1.grid(alpha=0.3)
    ax2.plot([0] + [r["blow"] for r in record], [0.0] + [1000.0 * (start - r["tip_after"]) for r in record], "o-")
    ax2.invert_yaxis()
    ax2.set_xlabel("blows")
    ax2.set_ylabel("tip's penetration by the blows [mm]")
    ax2.set_title("driving record")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(here / "drive_small_blows.png", dpi=110)
    for r in record:
        print(f"blow {r['blow']}: impact {r['impact_speed']:.3f} m/s, peak {r['peak_force']:.3g} N, set "
              f"{1000 * (r['tip_before'] - r['tip_after']):.2f} mm, energy {1000 * r['energy']:.2f} mJ")
    return 0


if __name__ == "__main__":
    sys.exit(main())
