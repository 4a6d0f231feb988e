#!/usr/bin/env python3
"""Writes the triaxial example's decks (free-format LS-DYNA keywords).

A cylindrical specimen, height twice its diameter, is prepared in a rigid
mould and then tested inside a latex membrane:

  prep_NAME.k  the mould (a rigid cylinder and two rigid platens, fixed),
               spheres generated loose in it (*DEMFEM_GENERATE) and grown
               frictionless (dense) to a mean stress (*DEMFEM_RADIUS_EXPANSION);
               writes prep_NAME.out/specimen.k
  tri_NAME_P.k the test at cell pressure P kPa: the specimen (*INCLUDE), the
               membrane (ELFORM 9) tied to the platens by shared nodes and
               carrying the cell pressure as a follower *LOAD_SEGMENT_SET, the
               bottom platen fixed, the top platen servo-controlled
               (*DEMFEM_SERVO): stage 1 holds the axial stress at P
               (isotropic consolidation), stage 2 drives the platen down at
               VMAX (the target steps far beyond reach, so the servo runs at
               its speed limit: strain control) to the final axial strain.

Grains, membrane and platens have their own friction (the couplings' FRICS).
Output regions: 1 the central third of the specimen (its stress and fabric).

Run: python3 make_decks.py [--out DIR]   (the full decks, the small variant and
     the validation series' loose and stiff-membrane variants of both)
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = HERE  # where the decks go (--out)

# Part and id plan: spheres part 1 (node ids from 100001 on, generated);
# FE parts 10 bottom platen, 11 top platen, 12 membrane (or 13 mould).
GRAINS, BOTTOM, TOP, MEMBRANE, MOULD = 1, 10, 11, 12, 13


class Case:
    def __init__(self, name, diameter, r_min, r_max, n_spheres, n_theta, n_z, pressures,
                 prep_end, consolidation, strain, strain_rate, mass_scale):
        self.name = name
        self.D = diameter
        self.R = diameter / 2
        self.H = 2 * diameter
        self.r_min, self.r_max = r_min, r_max
        self.n = n_spheres
        self.nt, self.nz = n_theta, n_z
        self.pressures = pressures  # kPa
        self.prep_end = prep_end
        self.consolidation = consolidation  # s: ramp and hold of the cell pressure
        self.strain = strain
        self.strain_rate = strain_rate
        self.mass_scale = mass_scale  # density scaling (quasi-static)


# Shear rates: the small variant is rate-independent at 0.25/s (on an earlier,
# coarser membrane its peak deviator was 165.1 kPa against 162.6 at 0.125/s,
# 1.5 %; 168.8 at 0.5/s), inertial number below 5e-4; the full one (grains
# twice as large) at 0.2/s keeps I below 1e-3 (8.8e-4 at 50 kPa).
# The membrane's elements are about half a grain (small) or a smallest grain's
# radius (full) on a side: a node pressed by the cell pressure onto a grain's
# top stays there only while the membrane's stiffness E t exceeds the node's
# load over the grain's radius, p A_node / R (tests/validation/
# triaxial_lattice_test.cpp); with elements as large as a grain the membrane
# slid into the pores and folded (an element collapsed at 10 % strain).
SMALL = Case("small", 8e-3, 0.40e-3, 0.50e-3, 900, 50, 32, [50, 100, 200], 0.3, 0.2, 0.20, 0.25, 100.0)
FULL = Case("full", 36e-3, 0.8e-3, 1.2e-3, 9000, 112, 72, [50, 100, 200], 0.4, 0.25, 0.20, 0.2, 100.0)

GRAIN_E, GRAIN_NU, GRAIN_RHO, GRAIN_FRIC, GRAIN_COR = 5e8, 0.25, 2650.0, 0.5, 0.5
LOOSE_PREP_FRIC = 1.0  # the grains' friction while the loose specimen grows
MEMBRANE_E, MEMBRANE_NU, MEMBRANE_T = 1.4e6, 0.49, 0.2e-3
PLATEN_T = 1e-3
MEMBRANE_FRIC, PLATEN_FRIC = 0.0, 0.3
MEMBRANE_SFP = 150.0
MEMBRANE_MASS_SCALE = 5.0  # beyond the grains': its nodes as heavy as a grain


def header(title, end, glstat, d3plot):
    return ["*KEYWORD", "*TITLE", title,
            "*CONTROL_TERMINATION", "$   ENDTIM", f"{end:.9g}",
            "*DATABASE_GLSTAT", f"{glstat:.9g}", "*DATABASE_BINARY_D3PLOT", f"{d3plot:.9g}"]


def grains(c, fric, pentol=0.01):
    """The grains' part and contact law; `pentol` the initial overlaps worth a
    warning (a specimen prepared under stress starts with overlaps of 1-2 %
    of the radius: its stress, not a meshing error)."""
    rho = GRAIN_RHO * c.mass_scale
    return ["*CONTROL_DISCRETE_ELEMENT", "$    NDAMP     TDAMP      FRIC", f"0.0,0.0,{fric}",
            "*DEMFEM_DE_MODEL", "$    MODEL       COR     FRICT      SKIN    PENTOL",
            f"1,{GRAIN_COR},0.0,0.2,{pentol}",
            "*MAT_ELASTIC", "$      MID        RO         E        PR", f"1,{rho},{GRAIN_E},{GRAIN_NU}",
            "*PART", "grains", f"{GRAINS},0,1"]


def rigid_part(pid, mid, secid, title, fixed):
    con = "1,7,7" if fixed else "1,4,7"  # fixed; or free along z only
    return [f"*MAT_RIGID", f"{mid},7850.0,2.0e11,0.3", con,
            "*SECTION_SHELL", f"{secid},2", f"{PLATEN_T}",
            "*PART", title, f"{pid},{secid},{mid}"]


class Mesh:
    def __init__(self, first_node=1):
        self.nodes, self.shells = [], []
        self.thick = []  # (element card, thickness card): *ELEMENT_SHELL_THICKNESS
        self.next_node, self.next_shell = first_node, 1

    def node(self, x, y, z):
        k = self.next_node
        self.nodes.append(f"{k},{x:.12g},{y:.12g},{z:.12g}")
        self.next_node += 1
        return k

    def shell(self, pid, n, thickness=None):
        """An element; with `thickness`, its own (else its section's)."""
        k = self.next_shell
        card = f"{k},{pid}," + ",".join(str(a) for a in n)
        if thickness is None:
            self.shells.append(card)
        else:
            self.thick.append((card, ",".join([f"{thickness:.9g}"] * 4)))
        self.next_shell += 1
        return k

    def cards(self):
        out = ["*NODE"] + self.nodes + ["*ELEMENT_SHELL"] + self.shells
        if self.thick:
            out.append("*ELEMENT_SHELL_THICKNESS")
            for card, t in self.thick:
                out += [card, t]
        return out


def ring(mesh, c, radius, z, faces_at=True):
    """nt nodes on a circle; with `faces_at` the polygon's flat faces, not its
    corners, lie at `radius` (so nothing round inside it pokes through)."""
    rc = radius / math.cos(math.pi / c.nt) if faces_at else radius
    return [mesh.node(rc * math.cos(2 * math.pi * k / c.nt), rc * math.sin(2 * math.pi * k / c.nt), z)
            for k in range(c.nt)]


def disc(mesh, c, pid, z, outer, up):
    """A platen: the nodes `outer` (the membrane's ring) and, inward, rings of
    half as many nodes each (while the count stays even and at least 8), a
    band of three triangles per outer pair between them, and a fan to a centre
    node; normals +z if `up`. A rigid flat disc needs no fine elements: each
    ring's radial step is its outer neighbour's spacing, so the elements are
    about as wide as long and a grain on the platen meets a few, not the
    hundred slivers of a fan of the membrane's nodes."""
    def face(n):
        return n if up else list(reversed(n))
    ring_, r = outer, c.R
    while len(ring_) % 2 == 0 and len(ring_) // 2 >= 8:
        n = len(ring_) // 2
        r -= 2.0 * math.pi * r / n
        if r <= 0.25 * c.R:
            break
        inner = [mesh.node(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n), z)
                 for k in range(n)]
        for k in range(n):
            i0, i1 = inner[k], inner[(k + 1) % n]
            o0, o1, o2 = ring_[2 * k], ring_[2 * k + 1], ring_[(2 * k + 2) % len(ring_)]
            for t in ([i0, o0, o1], [i0, o1, i1], [i1, o1, o2]):
                a = face(t)
                mesh.shell(pid, a + [a[2]])
        ring_ = inner
    centre = mesh.node(0.0, 0.0, z)
    for k in range(len(ring_)):
        a = face([centre, ring_[k], ring_[(k + 1) % len(ring_)]])
        mesh.shell(pid, a + [a[2]])


def tube(mesh, c, pid, radius, rings_, thickness=None):
    """Quads between consecutive node rings, normals outward."""
    for j in range(len(rings_) - 1):
        for k in range(c.nt):
            k1 = (k + 1) % c.nt
            mesh.shell(pid, [rings_[j][k], rings_[j][k1], rings_[j + 1][k1], rings_[j + 1][k]], thickness)


def coupling(surfid, frics, title, sfp=1.0):
    # BSORT 100 (the default): the search also comes sooner when anything
    # has moved far enough, so a quasi-static test needs it seldom (20 gave
    # the same bits at 11 % more coupling time).
    return ["*DEFINE_DE_TO_SURFACE_COUPLING_TITLE", title,
            "$    DESID    SURFID    DESTYP   SURFTYP", f"{GRAINS},{surfid},3,1",
            "$    FRICS     FRICD      DAMP     BSORT", f"{frics},0.0,0.3,100",
            "$      SFP       SFT", f"{sfp},1.0"]


def section(c):
    """The specimen's cross-section: the membrane's polygon, its faces at R."""
    return c.nt * c.R ** 2 * math.tan(math.pi / c.nt)


def region(c, around=True):
    """Region 1: the central third of the height, 0.8 of the radius (the
    fabric and stress inside); region 2: a cylinder well around the
    specimen (1.5 R, a quarter of the height beyond each end), holding all
    its spheres however it deforms: the Love-Weber sum over them is the
    whole specimen's, sum x (x) f over the tractions the membrane and
    platens put on it (each sphere's equilibrium), and that sum over the
    specimen's volume is its mean stress (triaxial.py scales region 2's
    stress by the region's volume over the specimen's, section times
    height). In the mould (`around` False) region 2 is the mould's
    inside, where the spheres are generated and whose stress the growth
    reaches: its radius that of the polygon's area."""
    return ["*DEMFEM_MEASURE_REGION", "$       ID      TYPE        DT", "1,2,0",
            f"0,0,{c.H / 3:.9g},0,0,{2 * c.H / 3:.9g},{0.8 * c.R:.9g}",
            "*DEMFEM_MEASURE_REGION", "2,2,0",
            f"0,0,{-0.25 * c.H:.9g},0,0,{1.25 * c.H:.9g},{1.5 * c.R:.9g}" if around else
            f"0,0,0,0,0,{c.H:.9g},{math.sqrt(section(c) / math.pi):.9g}"]


def write(path, lines):
    with open(path, "w") as f:
        f.write("\n".join(lines + ["*END"]) + "\n")


def prep_deck(c, loose=False):
    """The preparation; `loose`: the grains keep their friction while they
    grow (a loose specimen of the same grains), written as prep_NAME_loose.k."""
    mesh = Mesh()
    # Platens' contact faces at z = 0 and z = H (mid-planes half a thickness out).
    bottom_ring = ring(mesh, c, c.R, -PLATEN_T / 2)
    disc(mesh, c, BOTTOM, -PLATEN_T / 2, bottom_ring, True)
    top_ring = ring(mesh, c, c.R, c.H + PLATEN_T / 2)
    disc(mesh, c, TOP, c.H + PLATEN_T / 2, top_ring, False)
    rm = c.R + PLATEN_T / 2  # the mould's inner face at R
    # The mould's polygon is the membrane's (the same sides: no grain stands
    # out of the membrane later), its quads tall: a rigid cylinder needs no rows.
    rows = 4
    rings_ = [ring(mesh, c, rm, -PLATEN_T + (c.H + 2 * PLATEN_T) * j / rows) for j in range(rows + 1)]
    tube(mesh, c, MOULD, rm, rings_)
    # Generated at 0.78 of the final radii (a solid fraction near 0.3), grown dense.
    s0 = 0.78
    p_prep = 0.5 * min(c.pressures) * 1e3
    steps_rate = 4.0  # per second: a relative growth of 3e-5 a step
    lines = header(f"triaxial {c.name}: specimen preparation", c.prep_end, c.prep_end / 20, c.prep_end / 4)
    # Frictionless growth: dense; with friction, loose (twice the grains' own,
    # as DEM studies prepare loose assemblies: with 0.5 the full specimen
    # came out dense enough to end its shear at its starting volume).
    lines += grains(c, LOOSE_PREP_FRIC if loose else 0.0)
    lines += rigid_part(BOTTOM, 10, 10, "bottom platen", True)
    lines += rigid_part(TOP, 11, 11, "top platen", True)
    lines += rigid_part(MOULD, 13, 13, "mould", True)
    lines += mesh.cards()
    for pid, title in ((BOTTOM, "grains-bottom"), (TOP, "grains-top"), (MOULD, "grains-mould")):
        lines += coupling(pid, 0.0, title)
    lines += region(c, around=False)
    lines += ["*DEMFEM_GENERATE", "$      PID         N      RMIN      RMAX      SEED       RID",
              f"{GRAINS},{c.n},{s0 * c.r_min:.9g},{s0 * c.r_max:.9g},1,2",
              "*DEMFEM_RADIUS_EXPANSION", "$      RID      MODE    TARGET      RATE",
              f"2,2,{p_prep:.9g},{steps_rate}"]
    write(os.path.join(OUT, f"prep_{c.name}{'_loose' if loose else ''}.k"), lines)


def test_deck(c, kpa, loose=False, membrane_scale=1.0):
    """The test at `kpa`; on the loose specimen (tri_NAME_loose_P.k), or with
    the membrane's modulus times `membrane_scale` (tri_NAME_P_stiff.k; its
    density too, for the same wave speed and time step)."""
    p = kpa * 1e3
    area = section(c)
    # Node ids above the specimen's: its spheres follow the preparation
    # deck's own FE nodes (*DEMFEM_GENERATE numbers them after its largest id).
    mesh = Mesh(first_node=1000001)
    # Normals out of the specimen on all its faces: a closed, oriented
    # surface whose volume *DEMFEM_MEASURE_VOLUME measures.
    # Each platen: its disc (mid-plane half a thickness out, contact face at
    # z = 0 or H) and a band of its own up its side to a collar ring level
    # with that face. The membrane runs from collar to collar, its inner face
    # at R: below the specimen's edge the platen's side holds it (as the
    # platen's side and O-ring hold a real one); hinged at the platen's
    # mid-plane instead, its first row swung in under the cell pressure,
    # past the platen's edge and folded. The band is as thin as the membrane
    # (*ELEMENT_SHELL_THICKNESS): with the platen's 1 mm its rim, a contact
    # surface half a millimetre round, reached into the specimen's corner.
    rm = c.R + MEMBRANE_T / 2
    bottom_ring = ring(mesh, c, rm, -PLATEN_T / 2)
    disc(mesh, c, BOTTOM, -PLATEN_T / 2, bottom_ring, False)
    bottom_collar = ring(mesh, c, rm, 0.0)
    tube(mesh, c, BOTTOM, rm, [bottom_ring, bottom_collar], MEMBRANE_T)
    top_ring = ring(mesh, c, rm, c.H + PLATEN_T / 2)
    disc(mesh, c, TOP, c.H + PLATEN_T / 2, top_ring, True)
    top_collar = ring(mesh, c, rm, c.H)
    tube(mesh, c, TOP, rm, [top_collar, top_ring], MEMBRANE_T)
    middle = [ring(mesh, c, rm, c.H * j / c.nz) for j in range(1, c.nz)]
    membrane_start = len(mesh.shells)
    tube(mesh, c, MEMBRANE, rm, [bottom_collar] + middle + [top_collar])
    membrane_shells = mesh.shells[membrane_start:]
    t_cons = c.consolidation
    t_shear = c.strain / c.strain_rate
    end = t_cons + t_shear
    vmax = c.strain_rate * c.H
    # Stage 1: the servo target and the cell pressure ramp over half the
    # consolidation and hold; stage 2: the target steps out of reach.
    ramp = 0.5 * t_cons
    lines = header(f"triaxial {c.name}: cell pressure {kpa} kPa", end, end / 200, end / 10)
    lines += grains(c, GRAIN_FRIC, 0.05)
    lines += rigid_part(BOTTOM, 10, 10, "bottom platen", True)
    lines += rigid_part(TOP, 11, 11, "top platen (servo)", False)
    lines += ["*MAT_ELASTIC", "$      MID        RO         E        PR",
              f"12,{1000.0 * c.mass_scale * MEMBRANE_MASS_SCALE * membrane_scale:.9g},"
              f"{MEMBRANE_E * membrane_scale:.9g},{MEMBRANE_NU}",
              "*SECTION_SHELL", "12,9", f"{MEMBRANE_T}",
              "*PART", "membrane", f"{MEMBRANE},12,12"]
    lines += mesh.cards()
    # The membrane's own waves (it carries no damping of its own) damped by
    # mass-proportional damping of the FE nodes, D = 20 / t_consolidation:
    # the platens are fixed or servo-driven, so it acts on the membrane alone.
    lines += ["*DAMPING_GLOBAL", "$     LCID    VALDMP", f"0,{20.0 / t_cons:.6g}"]
    # The membrane's stable step is about 30 times the grains': its forces
    # (and the cell pressure on it) every 16 steps, at the positions half an
    # interval ahead (*CONTROL_SUBCYCLE, docs/keywords.md).
    lines += ["*CONTROL_SUBCYCLE", "$        K", "16"]
    # The cell pressure on the membrane (normals outward: a positive pressure pushes in).
    lines += ["*SET_SEGMENT", "1"]
    for s in membrane_shells:
        n = s.split(",")[2:]
        lines.append(",".join(n))
    lines += ["*DEFINE_CURVE", "1", f"0,0", f"{ramp:.9g},1", f"{10 * end:.9g},1",
              "*LOAD_SEGMENT_SET", "$     SSID      LCID        SF", f"1,1,{p:.9g}"]
    # The servo on the top platen: the spheres push it up (+z), the target
    # follows the pressure to t_cons, then steps to 100 times (unreachable).
    lines += ["*DEFINE_CURVE", "2", "0,0", f"{ramp:.9g},1", f"{t_cons:.9g},1",
              f"{t_cons * 1.0001:.9g},100", f"{10 * end:.9g},100"]
    # GAIN = 1 / (K tau) (docs/keywords.md, *DEMFEM_SERVO): K the specimen's
    # axial stiffness E_s A / H, E_s ~ E*^(2/3) p^(1/3) for Hertzian grains;
    # tau a twentieth of the consolidation.
    e_star = GRAIN_E / (2 * (1 - GRAIN_NU ** 2))
    stiffness = e_star ** (2 / 3) * p ** (1 / 3) * area / c.H
    gain = 1.0 / (stiffness * 0.05 * t_cons)
    lines += ["*DEMFEM_SERVO", "$      PID       DOF      LCID        SF      GAIN      VMAX",
              f"{TOP},3,2,{p * area:.9g},{gain:.6g},{vmax:.6g}"]
    lines += coupling(BOTTOM, PLATEN_FRIC, "grains-bottom")
    lines += coupling(TOP, PLATEN_FRIC, "grains-top")
    # A grain against the membrane is a grain against a thin sheet backed by
    # the cell fluid, not against a half-space of latex (whose Hertz contact
    # would let a grain sink half its radius in): SFP makes it as stiff as a
    # contact between grains (E* 1.8 MPa x 150).
    # (A stiffer membrane keeps the same contact: its E* grows with the
    # membrane's modulus, so SFP shrinks by as much.)
    lines += coupling(MEMBRANE, MEMBRANE_FRIC, "grains-membrane", MEMBRANE_SFP / membrane_scale)
    lines += region(c)
    # The specimen's volume inside the membrane and platens (volume_1.csv).
    lines += ["*SET_PART_LIST", "1", f"{BOTTOM},{TOP},{MEMBRANE}",
              "*DEMFEM_MEASURE_VOLUME", "$       ID      PSID        DT", "1,1,0"]
    specimen = f"prep_{c.name}_loose" if loose else f"prep_{c.name}"
    lines += ["*INCLUDE", f"{specimen}.out/specimen.k"]
    name = f"tri_{c.name}_loose_{kpa}" if loose else f"tri_{c.name}_{kpa}"
    write(os.path.join(OUT, name + ("_stiff" if membrane_scale != 1.0 else "") + ".k"), lines)


def write_case(c):
    """The preparation and the series of cell pressures."""
    prep_deck(c)
    for kpa in c.pressures:
        test_deck(c, kpa)


if __name__ == "__main__":
    import sys
    if len(sys.argv) == 3 and sys.argv[1] == "--out":
        OUT = sys.argv[2]
        os.makedirs(OUT, exist_ok=True)
    for c in (SMALL, FULL):
        write_case(c)
    # The variants the validation series runs (tests/triaxial): a loose
    # specimen, and a membrane ten times stiffer.
    for c in (SMALL, FULL):
        prep_deck(c, loose=True)
        test_deck(c, 100, loose=True)
        test_deck(c, 100, membrane_scale=10.0)
