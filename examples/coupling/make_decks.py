#!/usr/bin/env python3
"""Writes the DE-to-surface coupling example decks of this folder
(free-format LS-DYNA keywords):

  hopper.k    spheres filling a conical hopper of rigid shells and flowing out
              of its orifice (D/d = 8) under gravity
  conveyor.k  spheres dropped onto a belt: a fixed rigid plate whose surface
              moves at 1 m/s (LCVX), carrying them along

Run: python3 make_decks.py   (rewrites both decks beside it)
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def header(title, end_time, glstat, d3plot):
    return ["*KEYWORD", "*TITLE", title,
            "*CONTROL_TERMINATION", "$   ENDTIM", f"{end_time}",
            "*DATABASE_GLSTAT", f"{glstat}", "*DATABASE_BINARY_D3PLOT", f"{d3plot}",
            "*LOAD_BODY_Z", "$     LCID        SF", "0,9.81"]


def spheres(first, pid, origin, counts, spacing, radius, jitter=0.0, keep=lambda x: True):
    """A lattice of spheres; `jitter` shifts every other row so they do not stack;
    only the centres `keep` accepts are kept."""
    nodes, elems = [], []
    k = first
    for i in range(counts[0]):
        for j in range(counts[1]):
            for m in range(counts[2]):
                dx = jitter * ((j + m) % 2)
                x = (origin[0] + i * spacing + dx, origin[1] + j * spacing, origin[2] + m * spacing)
                if not keep(x):
                    continue
                nodes.append(f"{k},{x[0]:.9g},{x[1]:.9g},{x[2]:.9g}")
                elems.append(f"{k},{pid},0.0,0.0,{radius}")
                k += 1
    return nodes, elems


def sphere_material_cards(pid):
    return ["$ glass beads, LS-DYNA linear contact",
            "*MAT_ELASTIC", "$      MID        RO         E        PR", f"{pid},2500.0,1.0e7,0.3",
            "*SECTION_SOLID", f"{pid},1",
            "*PART", "beads", "$      PID     SECID       MID", f"{pid},{pid},{pid}",
            "*CONTROL_DISCRETE_ELEMENT",
            "$    NDAMP     TDAMP      FRIC     FRICR     NORMK    SHEARK",
            "0.5,0.3,0.5,0.02,0.01,0.2857"]


def rigid_cards(pid, title, thickness):
    return [f"*MAT_RIGID", "$      MID        RO         E        PR", f"{pid},7850.0,2.0e11,0.3",
            "$      CMO      CON1      CON2", "1,7,7",
            "*SECTION_SHELL", "$    SECID    ELFORM      SHRF       NIP", f"{pid},2,0.8333,2",
            "$       T1", f"{thickness}",
            "*PART", title, "$      PID     SECID       MID", f"{pid},{pid},{pid}"]


def coupling_cards(des_pid, surf_pid, frics, fricd, damp, lcvx=0):
    return ["*DEFINE_DE_TO_SURFACE_COUPLING",
            "$    DESID    SURFID    DESTYP   SURFTYP", f"{des_pid},{surf_pid},3,1",
            "$    FRICS     FRICD      DAMP     BSORT      LCVX      LCVY      LCVZ", f"{frics},{fricd},{damp},100,{lcvx},0,0"]


def hopper():
    # A cone from radius 0.1 m at z = 0.15 down to the orifice radius 0.02 m
    # at z = 0, 32 quads around and 8 up; normals point inward (toward the grains).
    around, up = 32, 8
    r_top, r_bot, h = 0.1, 0.02, 0.15
    nodes, elems = [], []
    nid = lambda a, b: 1 + b * around + (a % around)
    for b in range(up + 1):
        z = h * b / up
        r = r_bot + (r_top - r_bot) * b / up
        for a in range(around):
            phi = 2.0 * math.pi * a / around
            nodes.append(f"{nid(a, b)},{r * math.cos(phi):.9g},{r * math.sin(phi):.9g},{z:.9g}")
    e = 1
    for b in range(up):
        for a in range(around):
            # counter-clockwise seen from outside is outward: reverse for inward
            q = [nid(a, b), nid(a, b + 1), nid(a + 1, b + 1), nid(a + 1, b)]
            elems.append(f"{e},1,{q[0]},{q[1]},{q[2]},{q[3]}")
            e += 1
    first = len(nodes) + 1
    # Only spheres clear of the wall (its contact face lies half the 2 mm
    # thickness inside): none starts overlapping the hopper.
    slope = math.hypot(h, r_top - r_bot)

    def inside(x):
        rho = math.hypot(x[0], x[1])
        outward = ((rho - r_bot) * h - x[2] * (r_top - r_bot)) / slope
        return -outward > 0.005 + 0.001 + 0.0005

    bead_nodes, bead_elems = spheres(first, 2, (-0.05, -0.05, 0.08), (9, 9, 10), 0.0105, 0.005, 0.002, inside)
    lines = header("spheres flowing out of a conical hopper", 0.6, 0.005, 0.02)
    lines += rigid_cards(1, "hopper", 0.002)
    lines += sphere_material_cards(2)
    lines += ["*NODE"] + nodes + bead_nodes
    lines += ["*ELEMENT_SHELL"] + elems
    lines += ["*ELEMENT_DISCRETE_SPHERE"] + bead_elems
    lines += coupling_cards(2, 1, 0.3, 0.01, 0.3)
    return lines


def conveyor():
    # The belt: a 1.2 m x 0.2 m plate of 24 x 4 quads at z = 0, normals up.
    nx, ny, lx, ly = 24, 4, 1.2, 0.2
    nodes, elems = [], []
    nid = lambda i, j: 1 + j * (nx + 1) + i
    for j in range(ny + 1):
        for i in range(nx + 1):
            nodes.append(f"{nid(i, j)},{lx * i / nx:.9g},{ly * j / ny - 0.5 * ly:.9g},0.0")
    e = 1
    for j in range(ny):
        for i in range(nx):
            elems.append(f"{e},1,{nid(i, j)},{nid(i + 1, j)},{nid(i + 1, j + 1)},{nid(i, j + 1)}")
            e += 1
    first = len(nodes) + 1
    bead_nodes, bead_elems = spheres(first, 2, (0.05, -0.06, 0.03), (8, 8, 4), 0.015, 0.005, 0.003)
    lines = header("spheres dropped onto a conveyor belt moving at 1 m/s", 0.5, 0.005, 0.02)
    lines += rigid_cards(1, "belt", 0.002)
    lines += sphere_material_cards(2)
    lines += ["*DEFINE_CURVE", "$     LCID", "5", "0.0,1.0", "100.0,1.0"]
    lines += ["*NODE"] + nodes + bead_nodes
    lines += ["*ELEMENT_SHELL"] + elems
    lines += ["*ELEMENT_DISCRETE_SPHERE"] + bead_elems
    lines += coupling_cards(2, 1, 0.5, 0.01, 0.3, lcvx=5)
    return lines


def write(name, lines):
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines + ["*END"]) + "\n")


if __name__ == "__main__":
    write("hopper.k", hopper())
    write("conveyor.k", conveyor())
