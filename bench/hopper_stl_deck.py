#!/usr/bin/env python3
"""The hopper benchmark's demfem deck reading the same hopper.stl as LIGGGHTS.

make_hopper.py (../shared/peers/hopper) writes the hopper's triangles into
hopper.k as *NODE and *ELEMENT_SHELL cards; this writes hopper_stl.k beside
it, the same deck with those cards replaced by one *DEMFEM_SURFACE_STL card
on part 2 (its *PART, *SECTION_SHELL and *MAT_RIGID stay), so both codes
read one file.

Usage: hopper_stl_deck.py OUTDIR
"""
import os
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    lines = open(os.path.join(out, "hopper.k")).read().splitlines()
    n_spheres = None
    kept, keyword = [], None
    for line in lines:
        if line.startswith("*"):
            keyword = line.strip()
            if keyword == "*ELEMENT_SHELL":  # the hopper's triangles: from the STL now
                continue
            if keyword == "*END":
                kept += ["*DEMFEM_SURFACE_STL", "2, hopper.stl"]
        elif keyword == "*ELEMENT_SHELL":
            continue
        elif keyword == "*ELEMENT_DISCRETE_SPHERE_VOLUME":
            n_spheres = int(line.split(",")[0])  # the last sphere's node id
        kept.append(line)
    # The hopper's vertices follow the spheres' nodes in *NODE: drop them.
    result, keyword = [], None
    for line in kept:
        if line.startswith("*"):
            keyword = line.strip()
        elif keyword == "*NODE" and int(line.split(",")[0]) > n_spheres:
            continue
        result.append(line)
    open(os.path.join(out, "hopper_stl.k"), "w").write("\n".join(result) + "\n")


if __name__ == "__main__":
    main()
