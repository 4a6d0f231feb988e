#!/usr/bin/python3
"""Runs a jacking deck of make_decks.py and plots the pile's resistance
against its depth in the bed, beside the floor's reaction above the settled
bed's weight (the force balance of docs/validation.md, "Jacking"), and the tip's and
the shaft's shares of it.

    /usr/bin/python3 jacking.py [jack_small.k | jack.k] [--demfem PATH] [--no-run]

Writes DECK.out/ (demfem's results) and DECK_resistance.png. (Debian's
/usr/bin/python3 has matplotlib.) The pile's shaft is part 3, its tip part
5, the floor part 4 (rcforc.csv); the tip's end is the tip part's centre
(rbdout.csv) less half its length; the depth counts from there at the
pile's first contact.
"""
import argparse
import csv
import os
import subprocess
import sys
from pathlib import Path

SHAFT, FLOOR, TIP = 3, 4, 5
HALF_TIP = 0.006  # the tip's length / 2 (make_decks.py: one pile diameter)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def series(path, pid, column, key="surface"):
    out = {}
    for r in rows(path):
        if int(r[key]) == pid:
            out[float(r["time"])] = float(r[column])
    return out


def main():
    here = Path(__file__).resolve().parent
    ap = argparse.ArgumentParser()
    ap.add_argument("deck", nargs="?", default="jack_small.k")
    ap.add_argument("--demfem", default=str(here.parent.parent / "build" / "apps" / "demfem"))
    ap.add_argument("--no-run", action="store_true", help="plot the results already in DECK.out/")
    a = ap.parse_args()
    deck = (here / a.deck).resolve()
    out = deck.with_suffix(".out")
    if not a.no_run:
        subprocess.run([a.demfem, "run", str(deck), "-o", str(out)], check=True)
    shaft = series(out / "rcforc.csv", SHAFT, "fz")
    tip_force = series(out / "rcforc.csv", TIP, "fz")
    floor = series(out / "rcforc.csv", FLOOR, "fz")
    pile = {t: shaft[t] + tip_force[t] for t in shaft if t in tip_force}
    tip = {t: z - HALF_TIP for t, z in series(out / "rbdout.csv", TIP, "z", key="pid").items()}
    times = sorted(t for t in pile if t in floor and t in tip)
    # The settled bed's weight on the floor: its mean over 0.45-0.5 s.
    settled = [-floor[t] for t in times if 0.45 <= t <= 0.5]
    if not settled:
        sys.exit("no output between 0.45 and 0.5 s: the deck's glstat interval is too long")
    bed = sum(settled) / len(settled)
    touched = next((t for t in times if t > 0.5 and pile[t] > 1e-3 * bed), None)
    if touched is None:
        sys.exit("the pile never touched the bed")
    surface = tip[touched]
    depth = [1000.0 * (surface - tip[t]) for t in times if t >= touched]
    resistance = [pile[t] for t in times if t >= touched]
    tips = [tip_force[t] for t in times if t >= touched]
    shafts = [shaft[t] for t in times if t >= touched]
    balance = [-floor[t] - bed for t in times if t >= touched]

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 4.5))
    ax.plot(resistance, depth, label="pile's resistance, tip + shaft")
    ax.plot(tips, depth, label="tip (part 5)")
    ax.plot(shafts, depth, label="shaft (part 3)")
    ax.plot(balance, depth, "--", lw=0.8, label="floor's reaction above the settled bed")
    ax.invert_yaxis()
    ax.set_xlabel("force [N]")
    ax.set_ylabel("depth of the tip below the bed's surface [mm]")
    ax.set_title(f"{deck.name}: jacking at 50 mm/s (bed {bed:.3g} N)")
    ax.legend(loc="upper right", fontsize="small")
    ax.grid(alpha=0.3)
    png = here / (deck.stem + "_resistance.png")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"{png.name}: {len(depth)} points to {depth[-1]:.1f} mm; at the end tip {tips[-1]:.3g} N, shaft "
          f"{shafts[-1]:.3g} N, floor above the bed {balance[-1]:.3g} N")
    return 0


if __name__ == "__main__":
    os.environ.setdefault("MPLBACKEND", "Agg")
    sys.exit(main())
