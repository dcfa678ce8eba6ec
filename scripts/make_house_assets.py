#!/usr/bin/env python3
"""Writes the Roman-house object database (assets/): a Tuscan column, an
impluvium, a triclinium window and a two-leaf street door.

The paper places objects modelled in 3D Studio Max (its Fig. 9: triclinium
window, impluvium, Tuscan columns); Coniectura models its own from the
proportions written below, with no downloaded geometry. Units are metres,
y is up, every polygon is planar, convex and wound counter-clockwise seen from
outside. Each asset is made of closed shells (every edge shared by exactly two
faces). Rules fit an asset to the scope they insert it into, so its nominal
size only matters on the axes where the scope size is zero.

Coordinates are exact decimals (decimal.Decimal): ring directions are rounded
to 8 decimals once and radii to 0.1 mm, so every coordinate is an exact product
and every side quad of a turned part lies exactly in a plane (both of its
slanted edges meet the axis at the same point). The output is therefore the
same bytes on every platform. Run from the repository root:
    python3 scripts/make_house_assets.py [--out DIR]
"""
import argparse
import math
import os
from decimal import Decimal as Dec

SIDES = 16  # sides of every turned part of the column


def num(x):
    """An exact decimal as the shortest text: 0.5, -0.25, 2.8, 0."""
    s = format(x, "f")
    if "." in s:
        s = s.rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def mm(x):
    """A float length rounded to 0.1 mm, as an exact decimal."""
    return Dec(repr(round(x, 4))).quantize(Dec("0.0001"))


class Mesh:
    """Vertices (exact decimals) and faces (1-based vertex indices) in groups."""

    def __init__(self):
        self.v = []
        self.groups = []  # (name, [face, ...])

    def group(self, name):
        self.groups.append((name, []))

    def vertex(self, x, y, z):
        self.v.append((x, y, z))
        return len(self.v)

    def face(self, *idx):
        self.groups[-1][1].append(tuple(idx))

    def box(self, x0, y0, z0, x1, y1, z1):
        """An axis-aligned box as six outward-facing quads (one closed shell)."""
        b = len(self.v) + 1
        for z in (z0, z1):
            for y in (y0, y1):
                for x in (x0, x1):
                    self.vertex(x, y, z)
        i = lambda xi, yi, zi: b + xi + 2 * yi + 4 * zi
        self.face(i(0, 0, 1), i(1, 0, 1), i(1, 1, 1), i(0, 1, 1))  # +z
        self.face(i(1, 0, 0), i(0, 0, 0), i(0, 1, 0), i(1, 1, 0))  # -z
        self.face(i(1, 0, 1), i(1, 0, 0), i(1, 1, 0), i(1, 1, 1))  # +x
        self.face(i(0, 0, 0), i(0, 0, 1), i(0, 1, 1), i(0, 1, 0))  # -x
        self.face(i(0, 1, 1), i(1, 1, 1), i(1, 1, 0), i(0, 1, 0))  # +y
        self.face(i(0, 0, 0), i(1, 0, 0), i(1, 0, 1), i(0, 0, 1))  # -y

    def triangles(self):
        return sum(len(f) - 2 for _, faces in self.groups for f in faces)


def ring_directions(n):
    """Unit directions of an n-gon about y, a half step turned so that flats
    face +x, -x, +z and -z; counter-clockwise seen from above (+y)."""
    out = []
    for k in range(n):
        a = 2 * math.pi * (k + 0.5) / n
        out.append((Dec(repr(round(math.cos(a), 8))), Dec(repr(round(-math.sin(a), 8)))))
    return out


def lathe(mesh, profile, parts):
    """A turned solid: `profile` is [(y, r), ...] from the bottom cap up the
    outside to the top cap; `parts` is [(group, first band, last band), ...]
    (band i joins ring i and ring i + 1). Caps close the shell."""
    dirs = ring_directions(SIDES)
    rings = []
    for y, r in profile:
        rings.append([mesh.vertex(r * cx, y, r * cz) for cx, cz in dirs])
    n = SIDES
    for name, first, last in parts:
        mesh.group(name)
        if first == 0:
            mesh.face(*reversed(rings[0]))  # bottom cap, facing -y
        for i in range(first, last + 1):
            a, b = rings[i], rings[i + 1]
            for k in range(n):
                mesh.face(a[k], a[(k + 1) % n], b[(k + 1) % n], b[k])
        if last == len(rings) - 2:
            mesh.face(*rings[-1])  # top cap, facing +y


# --- Tuscan column -----------------------------------------------------------
# Vitruvius IV.7.2-3: lower diameter D = 1/7 of the height (base and capital
# included); the top of the shaft one fourth thinner than the bottom; base
# D/2 high: plinth D/4, torus with its fillet (apophysis) D/4; capital D/2
# high in three equal parts: abacus, echinus, hypotrachelium with its
# apophyge; abacus as wide as D. Base width 1.5 D from III.5.1 (Vitruvius gives
# no width for the Tuscan base). Interpretations, not Vitruvius: the plinth is
# square (Vitruvius IV.7.3 has it circular), the torus/fillet split (4:1), the
# fillet at the foot of the necking, the echinus a quarter round from 0.75 D to
# 0.94 D, and entasis after Vignola (straight lower third, then radii
# R cos(s a) with cos a = 3/4), since Vitruvius's entasis figure (III.3.13) is
# lost.
D = Dec("0.4")  # nominal lower diameter (m): height 2.8 m


def column():
    m = Mesh()
    H = 7 * D
    yb = D / 2           # top of the base, foot of the shaft
    ycap = H - D / 2     # top of the shaft, foot of the capital
    third = mm(float(D) / 6)
    half_w = D * Dec("0.75")  # plinth half-width: base 1.5 D wide
    m.group("plinth")
    m.box(-half_w, Dec(0), -half_w, half_w, D / 4, half_w)

    # base: a torus (a half round, 4/5 of D/4) and a fillet (1/5 of D/4)
    t0, t1 = D / 4, D / 4 + D / 5
    tc, tr = D * Dec("0.64"), D / 10  # torus centre radius and half-height
    bulge = tc + tr * Dec(repr(round(math.cos(math.pi / 6), 8)))
    fillet_r = D * Dec("0.54")
    profile = [
        (t0, tc),
        (t0 + tr / 2, mm(float(bulge))),
        (t1 - tr / 2, mm(float(bulge))),
        (t1, tc),
        (t1, fillet_r),
        (yb, fillet_r),
        # shaft: cylindrical lower third, then Vignola's diminution to 3/4 D
        (yb, D / 2),
        (yb + (ycap - yb) / 3, D / 2),
        (yb + 2 * (ycap - yb) / 3,
         mm(float(D / 2) * math.cos(0.5 * math.acos(0.75)))),
        (ycap, D * 3 / 8),
        # hypotrachelium: a fillet at its foot, then the necking at 3/4 D
        (ycap, D * Dec("0.41")),
        (ycap + mm(float(D) / 24), D * Dec("0.41")),
        (ycap + mm(float(D) / 24), D * 3 / 8),
        (ycap + third, D * 3 / 8),
        # echinus: a quarter round whose centre is at its inner top corner
        (H - third - mm(float(third) * math.sqrt(0.5)),
         D * 3 / 8 + mm(float(D) * 0.095 * math.sqrt(0.5))),
        (H - third, D * Dec("0.47")),
    ]
    lathe(m, profile, [("base", 0, 5), ("shaft", 6, 8), ("necking", 9, 12),
                       ("echinus", 13, 14)])
    m.group("abacus")
    m.box(-D / 2, H - third, -D / 2, D / 2, H, D / 2)
    note = [
        "Tuscan column, Vitruvius IV.7.2-3 (base width from III.5.1).",
        "Lower diameter D = %s m; height 7 D = %s m; base 1.5 D = %s m wide." % (
            num(D), num(H), num(2 * half_w)),
        "Plinth D/4 (square: an interpretation, Vitruvius IV.7.3 has it circular);",
        "torus and fillet together D/4; shaft 6 D, %d-sided, lower diameter D," % SIDES,
        "upper diameter 3/4 D (one fourth less), entasis after Vignola (lower third",
        "straight, then D/2 cos(s acos 3/4)), an interpretation: Vitruvius's figure is lost;",
        "capital D/2 in three equal parts: hypotrachelium with a fillet, echinus",
        "(quarter round to 0.94 D), square abacus D wide.",
        "Shells: plinth, turned body (base to echinus), abacus; they touch.",
        "Origin: centre of the plinth's underside; y up.",
    ]
    return "tuscan_column", note, m


# --- Impluvium ---------------------------------------------------------------
def impluvium():
    m = Mesh()
    o, i = Dec("0.5"), Dec("0.25")  # outer and inner half-widths: rims 0.25 m
    top, floor = Dec("0.3"), Dec("0.05")
    corners = [(-1, 1), (1, 1), (1, -1), (-1, -1)]  # ccw seen from above
    O = [m.vertex(sx * o, top, sz * o) for sx, sz in corners]
    I = [m.vertex(sx * i, top, sz * i) for sx, sz in corners]
    F = [m.vertex(sx * i, floor, sz * i) for sx, sz in corners]
    B = [m.vertex(sx * o, Dec(0), sz * o) for sx, sz in corners]
    m.group("rim")
    for k in range(4):
        n = (k + 1) % 4
        m.face(O[k], O[n], I[n], I[k])  # top of the rim
        m.face(B[k], B[n], O[n], O[k])  # outer wall
        m.face(I[k], I[n], F[n], F[k])  # inner wall, facing the basin
    m.group("floor")
    m.face(*F)
    m.group("bottom")
    m.face(*reversed(B))
    note = [
        "Impluvium: a shallow basin 1 x 1 m in plan and 0.3 m high, one closed shell.",
        "Rim walls 0.25 m wide, top at 0.3 m; basin floor at 0.05 m (0.25 m deep).",
        "Proportions are a modelling choice (the asset is fitted to its scope; Vitruvius",
        "VI.3.6 sizes the compluvium above it at 1/4 to 1/3 of the atrium width).",
        "Origin: centre of the underside; y up.",
    ]
    return "impluvium", note, m


# --- Triclinium window -------------------------------------------------------
def window():
    m = Mesh()
    d = Dec
    w, h, dep, t = d(1), d(1), d("0.1"), d("0.1")  # width, height, depth, frame
    m.group("frame")
    m.box(0, 0, 0, w, t, dep)              # sill
    m.box(0, h - t, 0, w, h, dep)          # lintel
    m.box(0, t, 0, t, h - t, dep)          # left jamb
    m.box(w - t, t, 0, w, h - t, dep)      # right jamb
    m.group("pane")
    m.box(t, t, d("0.03"), w - t, h - t, d("0.04"))
    m.group("grille")  # a transom bar and three mullions in front of the pane
    z0, z1, b = d("0.04"), d("0.07"), d("0.015")
    m.box(t, d("0.5") - b, z0, w - t, d("0.5") + b, z1)
    for x in (d("0.3"), d("0.5"), d("0.7")):
        m.box(x - b, t, z0, x + b, d("0.5") - b, z1)
        m.box(x - b, d("0.5") + b, z0, x + b, h - t, z1)
    note = [
        "Triclinium window: 1 x 1 x 0.1 m, facing +z; closed boxes that touch.",
        "Frame 0.1 m (sill, lintel, jambs) the full depth; pane 0.01 m thick,",
        "0.06 m behind the front; grille of one transom and three mullions",
        "0.03 m square in front of the pane, 0.03 m behind the front.",
        "Origin: bottom-left-back corner; y up.",
    ]
    return "triclinium_window", note, m


# --- Two-leaf street door ----------------------------------------------------
def door():
    m = Mesh()
    d = Dec
    w, h, dep, t = d(1), d(2), d("0.08"), d("0.1")
    m.group("frame")
    m.box(0, h - t, 0, w, h, dep)          # lintel
    m.box(0, 0, 0, t, h - t, dep)          # left jamb
    m.box(w - t, 0, 0, w, h - t, dep)      # right jamb
    gap, z0, z1, z2, inset = d("0.002"), d("0.02"), d("0.06"), d("0.075"), d("0.06")
    for name, x0, x1 in (("left_leaf", t, w / 2 - gap), ("right_leaf", w / 2 + gap, w - t)):
        m.group(name)
        m.box(x0, 0, z0, x1, h - t, z1)
        for y0, y1 in ((d("0.2"), d("0.8")), (d("1.0"), d("1.7"))):
            m.box(x0 + inset, y0, z1, x1 - inset, y1, z2)  # raised panel
    note = [
        "Two-leaf street door: 1 x 2 x 0.08 m, facing +z; closed boxes that touch.",
        "Frame 0.1 m (lintel, jambs) the full depth; leaves 0.04 m thick, 0.02 m",
        "behind the front, meeting with a 4 mm gap; each with two raised panels",
        "(0.2-0.8 m and 1.0-1.7 m) 0.015 m proud, inset 0.06 m from its edges.",
        "Origin: bottom-left-back corner; y up.",
    ]
    return "door_leaf", note, m


def write(path, name, note, mesh):
    lines = ["# made by scripts/make_house_assets.py\n"]
    lines += ["# %s\n" % s for s in note]
    lines.append("# %d vertices, %d faces, %d triangles\n" % (
        len(mesh.v), sum(len(f) for _, f in mesh.groups), mesh.triangles()))
    lines.append("o %s\n" % name)
    lines += ["v %s %s %s\n" % tuple(num(c) for c in p) for p in mesh.v]
    for g, faces in mesh.groups:
        lines.append("g %s\n" % g)
        lines += ["f %s\n" % " ".join(str(k) for k in f) for f in faces]
    with open(path, "w", newline="\n") as out:
        out.write("".join(lines))


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(root, "assets"),
                    help="folder to write into (default: assets/ of the repository)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for make in (column, impluvium, window, door):
        name, note, mesh = make()
        write(os.path.join(args.out, name + ".obj"), name, note, mesh)


if __name__ == "__main__":
    main()
