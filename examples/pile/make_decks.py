#!/usr/bin/env python3
"""The decks of the pile example: a geostatic bed poured into a cylindrical
chamber and a rigid pile jacked into it (docs/validation.md, "Geostatic bed"
and "Jacking").

    python3 make_decks.py            writes jack_small.k and jack.k

jack_small.k is the bed of the test suite (3000 spheres of 4 mm in a chamber
60 mm across, 5 piles of 12 mm: tests/validation/geostatic_bed_test.cpp);
jack.k 20 000 of the same grains in a chamber 110 mm across (27 grains, 9
piles) and a bed about 130 mm deep. The chamber's wall is frictionless (a held rigid
cylinder of shells), its floor a held rigid plate whose reaction is a
coupling's (rcforc.csv, part 4); the pile is two *DEMFEM_RIGID_SHAPE
cylinders moving as one, its shaft (part 3) and its tip (part 5, one
diameter long), held above the loose cloud until the bed has settled (0.5 s),
brought down fast to just above the bed, then jacked at 50 mm/s.
"""
import json
import math
import sys
from pathlib import Path

RHO = 2650.0  # the grains' density
RADIUS = 0.002  # the grains' radius


def deck(spheres, chamber, pile_radius, bed_top, depth, out, drive=None):
    """A bed of `spheres` grains in a chamber of radius `chamber`, the pile of
    `pile_radius` jacked from 10 mm above `bed_top` (the settled bed's
    expected top) to about `depth` into it; with `drive` (a dict: blows,
    ram mass, drop height, cushion stiffness), then let go and driven on by a
    ram through a cushion (see drive_blows). Returns the driving's timings."""
    # The loose cloud the spheres are generated in (about 0.27 solid), the
    # pile's tip above it, the wall above both.
    inside = chamber - 0.0006
    cloud = spheres * 4.0 / 3.0 * math.pi * RADIUS ** 3 / 0.27 / (math.pi * inside ** 2)
    z0 = cloud + 0.005
    height = z0 + 0.01
    fast = 6.0  # x 0.05 m/s: the descent to the bed
    t_fast = 0.51 + (z0 - (bed_top + 0.01)) / (fast * 0.05)
    jack_end = t_fast + 0.01 + (0.01 + depth) / 0.05
    timings = drive_timings(jack_end, drive) if drive else None
    end_time = timings["end"] if drive else jack_end
    lines = ["*KEYWORD", "*TITLE", f"pile jacked into a geostatic bed of {spheres} spheres",
             "*CONTROL_TERMINATION", f"{end_time:.4g}",
             "*DATABASE_GLSTAT", "0.00005" if drive else "0.005", "*DATABASE_BINARY_D3PLOT", "0.05",
             "*LOAD_BODY_Z", "0,9.81",
             "$ the grains: Hertz-Mindlin, COR 0.3, FRIC 0.5",
             "*MAT_ELASTIC", f"1,{RHO},5.0e7,0.25", "*PART", "sand", "1,0,1",
             "*CONTROL_DISCRETE_ELEMENT", "0.0,0.0,0.5", "*DEMFEM_DE_MODEL", "1,0.3"]
    # The wall: a held rigid cylinder of shells, about a grain diameter around.
    around = max(24, int(2 * math.pi * chamber / (2 * RADIUS)))
    up = 16
    lines += ["$ the chamber's wall: held, frictionless", "*MAT_RIGID", "2,7850.0,2.0e11,0.3", "1,7,7",
              "*SECTION_SHELL", "2,2", "0.001", "*PART", "wall", "2,2,2", "*NODE"]
    for k in range(up + 1):
        for a in range(around):
            phi = 2 * math.pi * a / around
            lines.append(f"{1000 + k * around + a},{chamber * math.cos(phi):.9g},{chamber * math.sin(phi):.9g},"
                         f"{height * k / up:.9g}")
    lines.append("*ELEMENT_SHELL")
    for k in range(up):
        for a in range(around):
            n = 1000 + k * around
            lines.append(f"{1 + k * around + a},2,{n + a},{n + (a + 1) % around},"
                         f"{n + around + (a + 1) % around},{n + around + a}")
    lines += ["*DEFINE_DE_TO_SURFACE_COUPLING", "1,2,3,1", "0.0,0.0,0.3,100,0,0,0"]
    # The floor plate, 4 x 4 quads, its top at z = 0.
    half = chamber + 0.01
    first_floor = 1000 + (up + 1) * around + 10
    lines += ["$ the floor: a held rigid plate (its reaction in rcforc.csv, part 4)",
              "*SECTION_SHELL", "4,2", "0.002", "*PART", "floor", "4,4,2", "*NODE"]
    for j in range(5):
        for i in range(5):
            lines.append(f"{first_floor + 5 * j + i},{-half + half * i / 2:.9g},{-half + half * j / 2:.9g},-0.001")
    lines.append("*ELEMENT_SHELL")
    first_floor_element = 1 + up * around + 10
    for j in range(4):
        for i in range(4):
            n = first_floor + 5 * j + i
            lines.append(f"{first_floor_element + 4 * j + i},4,{n},{n + 1},{n + 6},{n + 5}")
    lines += ["*DEFINE_DE_TO_SURFACE_COUPLING", "1,4,3,1", "0.5,0.5,0.3,100,0,0,0"]
    # The pile: two rigid cylinders moving as one, the tip (part 5, one pile
    # diameter long, flat-ended) under the shaft (part 3), so that rcforc.csv
    # splits the resistance; above the loose cloud; x, y, rotations held.
    tip_length = 2.0 * pile_radius
    z_tip, z1 = z0 + tip_length, z0 + 0.15
    lines += ["$ the pile's shaft (3) and tip (5): rigid cylinders (*DEMFEM_RIGID_SHAPE), four shells each",
              "$ for their mass; the same prescribed motion moves both",
              "*MAT_RIGID", "3,7850.0,2.0e11,0.3", "1,4,7", "*SECTION_SHELL", "3,2", "0.001",
              "*PART", "shaft", "3,3,3", "*PART", "tip", "5,3,3", "*NODE"]
    h = 0.6 * pile_radius
    corners = [(-h, -h), (h, -h), (h, h), (-h, h)]
    first_pile = first_floor + 30
    first_pile_element = first_floor_element + 20
    elements = []
    for part, (lo, hi), base in ((3, (z_tip, z1), first_pile), (5, (z0, z_tip), first_pile + 8)):
        for k, (x, y) in enumerate(corners):
            lines.append(f"{base + k},{x:.9g},{y:.9g},{lo:.9g}")
            lines.append(f"{base + 4 + k},{x:.9g},{y:.9g},{hi:.9g}")
        for k in range(4):
            elements.append(f"{first_pile_element + len(elements)},{part},{base + k},{base + (k + 1) % 4},"
                            f"{base + 4 + (k + 1) % 4},{base + 4 + k}")
    lines += ["*ELEMENT_SHELL"] + elements
    lines += ["*DEMFEM_RIGID_SHAPE", f"3,2,0,0,{0.5 * (z_tip + z1):.9g}", "0,0,1", f"{pile_radius},{z1 - z_tip:.9g}",
              "*DEMFEM_RIGID_SHAPE", f"5,2,0,0,{0.5 * (z0 + z_tip):.9g}", "0,0,1", f"{pile_radius},{tip_length:.9g}"]
    # Held to 0.5 s, down at 300 mm/s to 10 mm above the bed, then 50 mm/s;
    # when driven, brought to rest at the jacking's end and let go.
    jacked = ["0.0,0.0", "0.5,0.0", f"0.51,-{fast}", f"{t_fast:.6g},-{fast}", f"{t_fast + 0.01:.6g},-1.0"]
    jacked += [f"{jack_end - 0.01:.6g},-1.0", f"{jack_end:.6g},0.0", "100.0,0.0"] if drive else ["100.0,-1.0"]
    death = f",0,{jack_end:.6g}" if drive else ""
    lines += ["$ the pile's speed (x 0.05 m/s): held, brought down, jacked", "*DEFINE_CURVE", "9"] + jacked
    lines += ["*BOUNDARY_PRESCRIBED_MOTION_RIGID", f"3,3,0,9,0.05{death}", f"5,3,0,9,0.05{death}",
              "*SET_PART_LIST", "6", "3,5",
              "*DEFINE_DE_TO_SURFACE_COUPLING", "1,6,3,0", "0.5,0.5,0.3,100,0,0,0"]
    if drive:
        top = [(first_pile + 4 + k) for k in range(4)]  # the shaft's top corners
        lines += drive_blows(drive, timings, corners, z1, top, first_pile + 30, first_pile_element + 20, fast)
    # The mould of the generation (the chamber's inside, about 0.3 solid),
    # and a measurement region per 12 mm layer of the bed.
    lines += ["*DEMFEM_MEASURE_REGION", "1,2,0", f"0,0,0.0,0,0,{cloud:.6g},{inside:.9g}"]
    z = 0.008
    layer = 2
    while z + 0.012 < bed_top - 0.01:
        lines += ["*DEMFEM_MEASURE_REGION", f"{layer},2,0.05", f"0,0,{z:.6g},0,0,{z + 0.012:.6g},{chamber}"]
        z += 0.012
        layer += 1
    lines += ["*DEMFEM_GENERATE", f"1,{spheres},{RADIUS},{RADIUS},3,1", "*END"]
    Path(out).write_text("\n".join(lines) + "\n")
    return timings


CUSHION = 0.005  # the cushion's free length, between the shaft's top and the ram
LIFT = 0.04  # s: a lift of the ram, from rest to rest


def drive_timings(jack_end, drive):
    """The blows' lift windows: each lift raises the ram by the drop height
    (a velocity triangle over LIFT), then it falls freely, strikes, and
    rests on the cushion until the next."""
    fall = math.sqrt(2.0 * drive["height"] / 9.81)
    cycle = LIFT + fall + 0.06
    lifts = [jack_end + 0.05 + b * cycle for b in range(drive["blows"])]
    return {"jack_end": jack_end, "lifts": lifts, "cycle": cycle, "fall": fall, "end": lifts[-1] + cycle}


def drive_blows(drive, timings, corners, z_head, top, first_node, first_element, fast):
    """The ram (part 7, *PART_INERTIA of the drive's mass, one rigid quad
    CUSHION above the shaft's top; x, y and the rotations held), the cushion
    (four compression-only springs, *MAT_SPRING_NONLINEAR_ELASTIC, from the
    shaft's top corners to the ram's), and the ram's motions: with the pile
    while it is jacked, then a lift before each blow."""
    ram, k = drive["ram"], drive["cushion"]
    lines = ["$ the ram: rigid, its mass given; x, y and rotations held", "*MAT_RIGID", "7,7850.0,2.0e11,0.3",
             "1,4,7", "*SECTION_SHELL", "7,2", "0.001", "*PART_INERTIA", "ram", "7,7,7",
             f"0,0,{z_head + CUSHION:.9g},{ram}", f"{ram * 1e-4},0,0,{ram * 1e-4},0,{ram * 1e-4}", "0,0,0,0,0,0",
             "*NODE"]
    for q, (x, y) in enumerate(corners):
        lines.append(f"{first_node + q},{x:.9g},{y:.9g},{z_head + CUSHION:.9g}")
    lines += ["*ELEMENT_SHELL", f"{first_element},7,{first_node},{first_node + 1},{first_node + 2},{first_node + 3}"]
    lines += ["$ the cushion: compression only, K / 4 each", "*SECTION_DISCRETE", "8", "*PART", "cushion", "8,8,8",
              "*MAT_SPRING_NONLINEAR_ELASTIC", "8,11", "*DEFINE_CURVE", "11", f"-1.0,-{k / 4:.9g}", "0.0,0.0",
              "1.0,0.0", "*ELEMENT_DISCRETE"]
    for q in range(4):
        lines.append(f"{first_element + 1 + q},8,{top[q]},{first_node + q}")
    # The ram follows the pile while it is jacked, then each lift raises it
    # by the drop height: velocity 2 H / LIFT at the window's middle.
    v = 2.0 * drive["height"] / LIFT
    lift = ["0.0,0.0"]
    for t in timings["lifts"]:
        lift += [f"{t:.6g},0.0", f"{t + 0.5 * LIFT:.6g},{v:.9g}", f"{t + LIFT:.6g},0.0"]
    lift.append("100.0,0.0")
    lines += ["*DEFINE_CURVE", "12"] + lift
    lines += ["*BOUNDARY_PRESCRIBED_MOTION_RIGID", f"7,3,0,9,0.05,0,{timings['jack_end']:.6g}"]
    for t in timings["lifts"]:
        lines.append(f"7,3,0,12,1.0,0,{t + LIFT:.6g},{t:.6g}")
    return lines


def bed_top(spheres, chamber, fraction=0.55):
    """The settled bed's top at a solid fraction of about 0.55."""
    return spheres * 4.0 / 3.0 * math.pi * RADIUS ** 3 / fraction / (math.pi * chamber ** 2)


def main():
    here = Path(__file__).resolve().parent
    small = (3000, 0.03)
    large = (20000, 0.055)
    for (n, r), name, depth in ((small, "jack_small.k", 0.02), (large, "jack.k", 0.06)):
        deck(n, r, 0.006, bed_top(n, r), depth, here / name)
        print(f"{name}: {n} spheres, chamber {2 * r * 1000:.0f} mm, bed about {bed_top(n, r) * 1000:.0f} mm deep")
    # Driven: jacked 10 mm in, then blows of a 50 g ram dropped 10 mm on a
    # cushion of 4.9e5 N/m (a contact of about 1 ms).
    drive = {"blows": 6, "ram": 0.05, "height": 0.01, "cushion": 4.9e5}
    n, r = small
    timings = deck(n, r, 0.006, bed_top(n, r), 0.01, here / "drive_small.k", drive)
    # The pile's mass: its eight rigid shells (1 mm of steel, 1.2 r wide),
    # the shaft 150 mm less the tip's 12 mm long.
    side = 1.2 * 0.006
    pile_mass = 4 * side * 0.15 * 0.001 * 7850.0
    (here / "drive_small.json").write_text(json.dumps({**drive, **timings, "pile_mass": pile_mass}, indent=1) + "\n")
    print(f"drive_small.k: {drive['blows']} blows of {drive['ram']} kg dropped {drive['height'] * 1000:.0f} mm, "
          f"to t = {timings['end']:.3g} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
