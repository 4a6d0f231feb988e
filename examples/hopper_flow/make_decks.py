#!/usr/bin/env python3
"""Writes the decks of the hopper-flow example (free-format LS-DYNA keywords):
a flat-bottomed cylindrical silo of rigid shells, filled by a particle source
(*DEFINE_DE_INJECTION) with beads of 3.6-4.4 mm, whose orifice of diameter D
is closed by a gate (a disk of its own part in a coupling that dies, DT, at
t_open) and then discharges into a sink (*DEFINE_DE_ACTIVE_REGION deletes
what falls 5 cm below the orifice). One deck per D/d in RATIOS.

Run: python3 make_decks.py   (writes silo_D05.k ... beside it)
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
RATIOS = (5, 7, 9, 11, 13, 15)
D_BEAD = 0.004              # mean bead diameter, m
R_SILO, H_SILO = 0.075, 0.2  # silo radius and wall height, m
T_FILL, T_OPEN, T_END = 0.5, 0.7, 1.1
AROUND = 48


def cards(d_orifice):
    r_o = 0.5 * d_orifice
    nodes, shells = [], []
    nid = [0]

    def node(x, y, z):
        nid[0] += 1
        nodes.append(f"{nid[0]},{x:.9g},{y:.9g},{z:.9g}")
        return nid[0]

    eid = [0]

    def shell(pid, n):
        eid[0] += 1
        shells.append(f"{eid[0]},{pid}," + ",".join(str(k) for k in n))

    # Part 1: the wall (8 rings up) and the bottom annulus (6 rings out from the orifice).
    rings = []
    for b in range(6):
        r = r_o + (R_SILO - r_o) * b / 5
        rings.append([node(r * math.cos(2 * math.pi * a / AROUND), r * math.sin(2 * math.pi * a / AROUND), 0.0)
                      for a in range(AROUND)])
    for b in range(1, 9):
        z = H_SILO * b / 8
        rings.append([node(R_SILO * math.cos(2 * math.pi * a / AROUND), R_SILO * math.sin(2 * math.pi * a / AROUND), z)
                      for a in range(AROUND)])
    for b in range(len(rings) - 1):
        lo, hi = rings[b], rings[b + 1]
        for a in range(AROUND):
            shell(1, [lo[a], lo[(a + 1) % AROUND], hi[(a + 1) % AROUND], hi[a]])
    # Part 3: the gate, a disk 1 mm below the bottom, a little wider than the orifice.
    centre = node(0.0, 0.0, -0.001)
    rim = [node(1.2 * r_o * math.cos(2 * math.pi * a / AROUND), 1.2 * r_o * math.sin(2 * math.pi * a / AROUND), -0.001)
           for a in range(AROUND)]
    for a in range(AROUND):
        shell(3, [centre, rim[a], rim[(a + 1) % AROUND], rim[(a + 1) % AROUND]])

    lines = ["*KEYWORD", "*TITLE", f"silo discharge, D = {d_orifice * 1e3:.1f} mm (D/d = {d_orifice / D_BEAD:g})",
             "*CONTROL_TERMINATION", f"{T_END}",
             "*DATABASE_GLSTAT", "0.005", "*DATABASE_BINARY_D3PLOT", "0.05",
             "*LOAD_BODY_Z", "0,9.81",
             "$ beads: glass, LS-DYNA's linear contact with friction and rolling friction",
             "*MAT_ELASTIC", "2,2500.0,1.0e7,0.3", "*SECTION_SOLID", "2,1",
             "*PART", "beads", "2,2,2",
             "*CONTROL_DISCRETE_ELEMENT", "0.5,0.3,0.5,0.05,0.01,0.2857",
             "$ a wide Verlet skin: the grains fall fast out of the source and the orifice",
             "*DEMFEM_DE_MODEL", "0,1.0,0.0,1.0",
             "$ the silo and the gate: fixed rigid shells",
             "*MAT_RIGID", "1,7850.0,2.0e11,0.3", "1,7,7",
             "*SECTION_SHELL", "1,2,0.8333,2", "0.002",
             "*PART", "silo", "1,1,1", "*PART", "gate", "3,1,1",
             "*NODE"] + nodes + ["*ELEMENT_SHELL"] + shells
    # The source fills the silo from above (5 kg/s for 0.5 s); the sink
    # takes what falls 5 cm below the orifice.
    lines += ["*DEFINE_DE_INJECTION",
              "$      PID       SID        XC        YC        ZC        XL        YL       CID",
              "2,0,0.0,0.0,0.18,0.09,0.09,0",
              "$    RMASS      RMIN      RMAX        VX        VY        VZ      TBEG      TEND",
              f"5.0,0.0018,0.0022,0.0,0.0,-1.0,0.0,{T_FILL}",
              "$    IFUNC      SEED", "0,1",
              "*DEFINE_BOX", "1,-0.2,0.2,-0.2,0.2,-0.05,0.3",
              "*DEFINE_DE_ACTIVE_REGION", "1,1"]
    # Beads against the silo, and against the gate until it opens (DT).
    for surf, death in ((1, 1e20), (3, T_OPEN)):
        lines += ["*DEFINE_DE_TO_SURFACE_COUPLING", f"2,{surf},3,1", "0.5,0.05,0.3,100,0,0,0",
                  "$      SFP       SFT   CID_RCF        BT        DT", f"1.0,1.0,0,0.0,{death}"]
    return lines


def main():
    for ratio in RATIOS:
        path = os.path.join(HERE, f"silo_D{ratio:02d}.k")
        with open(path, "w") as f:
            f.write("\n".join(cards(ratio * D_BEAD)) + "\n")
        print("wrote", path)


if __name__ == "__main__":
    main()
