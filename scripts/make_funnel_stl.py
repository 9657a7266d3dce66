#!/usr/bin/python3
"""Generates examples/hopper/funnel.stl: a conical hopper with an outlet tube.

Dimensions (millimetres, as CAD files usually are; the scene loads the file
with scale 1e-3 to get SI metres):

    z = 80  ----  top opening, radius 40 (open)
             \\  /   cone, half-angle atan(34 / 50) = 34.2 deg from the vertical
    z = 30    ||    outlet, radius 6: the cone meets the tube here
    z = 20    ||    bottom of the vertical outlet tube, radius 6 (open)

The axis is +z through the origin. The surface is faceted with 48 segments
around; each band (cone, tube) is one row of quads split into two triangles,
so the file has 4 * 48 = 192 facets on 3 * 48 = 144 distinct vertices. The
facets of a band between two rings at the same angles are planar trapezoids,
so finer rows along the slant would not change the shape.

Facet normals (right-hand rule on the vertex order) point into the funnel,
where the particles are, as for Kiesel's generated walls. Every vertex is
formatted once and reused, so shared vertices have identical text and
read_stl's welding merges them exactly.

Usage: /usr/bin/python3 scripts/make_funnel_stl.py [output.stl]
"""

import math
import os
import sys

SEGMENTS = 48
# (z, radius) of the rings from bottom to top, in mm.
RINGS = [(20.0, 6.0), (30.0, 6.0), (80.0, 40.0)]


def fmt(x):
    s = "%.6f" % x
    return "0.000000" if s == "-0.000000" else s  # one spelling for zero


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.join(here, "..", "examples", "hopper", "funnel.stl")
    out_path = sys.argv[1] if len(sys.argv) > 1 else default

    # Vertex coordinates are rounded to the printed text first, so that the
    # normals are computed from exactly what the file holds.
    rings = []
    for z, r in RINGS:
        ring = []
        for k in range(SEGMENTS):
            phi = 2.0 * math.pi * k / SEGMENTS
            ring.append(tuple(float(fmt(c)) for c in (r * math.cos(phi), r * math.sin(phi), z)))
        rings.append(ring)

    def text(v):
        return " ".join(fmt(c) for c in v)

    facets = []
    for lower, upper in zip(rings, rings[1:]):
        for k in range(SEGMENTS):
            k1 = (k + 1) % SEGMENTS
            # Clockwise seen from outside => normal towards the axis (inside).
            facets.append((lower[k], upper[k1], lower[k1]))
            facets.append((lower[k], upper[k], upper[k1]))

    lines = ["solid funnel"]
    for a, b, c in facets:
        u = [b[i] - a[i] for i in range(3)]
        w = [c[i] - a[i] for i in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        length = math.sqrt(sum(x * x for x in n))
        lines.append("  facet normal " + text([x / length for x in n]))
        lines.append("    outer loop")
        for v in (a, b, c):
            lines.append("      vertex " + text(v))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid funnel")

    with open(out_path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
