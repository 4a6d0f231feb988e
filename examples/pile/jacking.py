#!/usr/bin/python3
"""Runs a jacking deck of make_decks.py and plots the pile's resistance
against its depth in the bed, beside the floor's reaction above the settled
bed's weight (the force balance of docs/validation.md, "Jacking").

    /usr/bin/python3 jacking.py [jack_small.k | jack.k] [--demfem PATH] [--no-run]

Writes DECK.out/ (demfem's results) and DECK_resistance.png. (Debian's
/usr/bin/python3 has matplotlib.) The pile is part 3, the floor part 4
(rcforc.csv); the pile's tip is its centre (rbdout.csv) less half its
length; the depth counts from the tip's height at its first contact.
"""
import argparse
import csv
import os
import subprocess
import sys
from pathlib import Path

PILE, FLOOR = 3, 4
HALF_LENGTH = 0.075  # the pile shape's length / 2 (make_decks.py)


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
    pile = series(out / "rcforc.csv", PILE, "fz")
    floor = series(out / "rcforc.csv", FLOOR, "fz")
    tip = {t: z - HALF_LENGTH for t, z in series(out / "rbdout.csv", PILE, "z", key="pid").items()}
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
    balance = [-floor[t] - bed for t in times if t >= touched]

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 4.5))
    ax.plot(resistance, depth, label="pile's resistance (rcforc, part 3)")
    ax.plot(balance, depth, "--", label="floor's reaction above the settled bed")
    ax.invert_yaxis()
    ax.set_xlabel("force [N]")
    ax.set_ylabel("depth of the tip below the bed's surface [mm]")
    ax.set_title(f"{deck.name}: jacking at 50 mm/s (bed {bed:.3g} N)")
    ax.legend(loc="lower left")
    ax.grid(alpha=0.3)
    png = here / (deck.stem + "_resistance.png")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"{png.name}: {len(depth)} points to {depth[-1]:.1f} mm, resistance {resistance[-1]:.3g} N at the end")
    return 0


if __name__ == "__main__":
    os.environ.setdefault("MPLBACKEND", "Agg")
    sys.exit(main())
