#!/usr/bin/env python3
"""Checks the object database (assets/*.obj) that scripts/make_house_assets.py
writes. For every asset: each face has at least three distinct vertices, is
planar (to 1e-9 of its size), convex, of non-zero area, and no two faces are
the same; every edge is shared by exactly two faces, traversed once each way
(closed, consistently wound); every shell (faces connected through their
vertices) encloses a positive signed volume (outward normals); the bounding
box is the nominal one; the header and `o`/`g` names are there. Then it runs
the generator twice into temporary folders and requires both runs to
reproduce the files in assets/ byte for byte.

Standard library only. Run from anywhere:
    python3 tests/assets_check.py
Exits 0 when every check passes, 1 otherwise (each failure printed).
"""
import filecmp
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ASSETS = os.path.join(ROOT, "assets")
GENERATOR = os.path.join(ROOT, "scripts", "make_house_assets.py")
HEADER = "# made by scripts/make_house_assets.py"

# name: (bounding-box minimum, maximum (m), closed, most triangles)
# The window and the door are unions of closed boxes, so they are closed too.
NOMINAL = {
    "tuscan_column": ((-0.3, 0.0, -0.3), (0.3, 2.8, 0.3), True, 600),
    "impluvium": ((-0.5, 0.0, -0.5), (0.5, 0.3, 0.5), True, None),
    "triclinium_window": ((0.0, 0.0, 0.0), (1.0, 1.0, 0.1), True, None),
    "door_leaf": ((0.0, 0.0, 0.0), (1.0, 2.0, 0.08), True, None),
}
PLANAR = 1e-9   # largest distance of a vertex from the face's plane / face size
BOX = 1e-9      # bounding-box tolerance (m)

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL " + msg)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def parse(path):
    """Returns (lines, vertices, faces, objects, groups); a face is
    (line number, group, [0-based vertex index, ...])."""
    v, faces, objects, groups = [], [], [], []
    group = None
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for n, line in enumerate(lines, 1):
        tok = line.split()
        if not tok or tok[0].startswith("#"):
            continue
        if tok[0] == "v":
            if len(tok) != 4:
                fail("%s:%d: a vertex needs three coordinates" % (path, n))
                continue
            v.append(tuple(float(t) for t in tok[1:]))
        elif tok[0] == "f":
            idx = []
            for t in tok[1:]:
                k = int(t.split("/")[0])
                idx.append(k - 1 if k > 0 else len(v) + k)
            faces.append((n, group, idx))
        elif tok[0] == "o":
            objects.append(" ".join(tok[1:]))
        elif tok[0] == "g":
            group = " ".join(tok[1:])
            groups.append(group)
        else:
            fail("%s:%d: unexpected statement '%s'" % (path, n, tok[0]))
    return lines, v, faces, objects, groups


def newell(pts):
    n = [0.0, 0.0, 0.0]
    for i, p in enumerate(pts):
        q = pts[(i + 1) % len(pts)]
        n[0] += (p[1] - q[1]) * (p[2] + q[2])
        n[1] += (p[2] - q[2]) * (p[0] + q[0])
        n[2] += (p[0] - q[0]) * (p[1] + q[1])
    return tuple(n)  # twice the area times the unit normal


def check_face(where, pts):
    """Face-local checks; returns True when the face is usable."""
    if len(pts) < 3:
        fail("%s: face has %d vertices" % (where, len(pts)))
        return False
    if len(set(pts)) != len(pts):
        fail("%s: face repeats a vertex position" % where)
        return False
    size = max(dot(sub(p, q), sub(p, q)) ** 0.5 for p in pts for q in pts)
    n = newell(pts)
    area = 0.5 * dot(n, n) ** 0.5
    if not area > 1e-12 * size * size:
        fail("%s: face has zero area" % where)
        return False
    u = tuple(c / (2 * area) for c in n)
    c = tuple(sum(p[i] for p in pts) / len(pts) for i in range(3))
    off = max(abs(dot(u, sub(p, c))) for p in pts)
    if off > PLANAR * size:
        fail("%s: face is not planar (a vertex %.3g m off its plane, %.3g of its size)"
             % (where, off, off / size))
    for i in range(len(pts)):
        a, b, d = pts[i - 1], pts[i], pts[(i + 1) % len(pts)]
        turn = dot(cross(sub(b, a), sub(d, b)), u)
        if not turn > 1e-12 * size * size:
            fail("%s: face is not strictly convex at its vertex %d" % (where, i + 1))
            break
    return True


def shells(nv, faces):
    """Groups faces connected through shared vertex indices (union-find)."""
    parent = list(range(nv))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for _, _, idx in faces:
        for k in idx[1:]:
            parent[find(k)] = find(idx[0])
    out = {}
    for f in faces:
        out.setdefault(find(f[2][0]), []).append(f)
    return list(out.values())


def signed_volume(v, faces):
    vol = 0.0
    for _, _, idx in faces:
        p0 = v[idx[0]]
        for a, b in zip(idx[1:-1], idx[2:]):
            vol += dot(p0, cross(v[a], v[b])) / 6.0
    return vol


def check_asset(name, spec):
    lo_n, hi_n, closed, max_tris = spec
    path = os.path.join(ASSETS, name + ".obj")
    if not os.path.isfile(path):
        fail("%s: missing" % path)
        return None
    lines, v, faces, objects, groups = parse(path)
    rel = os.path.relpath(path, ROOT)
    if not lines or lines[0] != HEADER:
        fail("%s: first line is not '%s'" % (rel, HEADER))
    if objects != [name]:
        fail("%s: expected one 'o %s', found %s" % (rel, name, objects))
    if not groups:
        fail("%s: no 'g' groups" % rel)
    if not faces:
        fail("%s: no faces" % rel)
        return None
    good = []
    seen = {}
    for n, g, idx in faces:
        where = "%s:%d" % (rel, n)
        if g is None:
            fail("%s: face outside any 'g' group" % where)
        if any(k < 0 or k >= len(v) for k in idx):
            fail("%s: face refers to a missing vertex" % where)
            continue
        if len(set(idx)) != len(idx):
            fail("%s: face repeats a vertex index" % where)
            continue
        pts = [v[k] for k in idx]
        if not check_face(where, pts):
            continue
        key = tuple(sorted(pts))
        if key in seen:
            fail("%s: duplicate of the face on line %d" % (where, seen[key]))
        seen[key] = n
        good.append((n, g, idx))
    used = sorted({k for _, _, idx in faces for k in idx})
    if len(used) != len(v):
        fail("%s: %d vertices belong to no face" % (rel, len(v) - len(used)))

    if closed:
        directed = {}
        for n, _, idx in good:
            for a, b in zip(idx, idx[1:] + idx[:1]):
                directed.setdefault((a, b), []).append(n)
        for (a, b), lines_ab in directed.items():
            if len(lines_ab) > 1:
                fail("%s: edge %d-%d traversed the same way by faces on lines %s "
                     "(inconsistent winding or a non-manifold edge)"
                     % (rel, a + 1, b + 1, lines_ab))
            back = directed.get((b, a), [])
            if len(lines_ab) + len(back) != 2:
                fail("%s: edge %d-%d is shared by %d faces, not 2 (lines %s)"
                     % (rel, a + 1, b + 1, len(lines_ab) + len(back), lines_ab + back))

    parts = shells(len(v), good)
    for part in parts:
        vol = signed_volume(v, part)
        if not vol > 0:
            fail("%s: the shell of the face on line %d has signed volume %.6g "
                 "(inward winding)" % (rel, part[0][0], vol))
    volume = signed_volume(v, good)

    lo = tuple(min(p[i] for p in v) for i in range(3))
    hi = tuple(max(p[i] for p in v) for i in range(3))
    for i, axis in enumerate("xyz"):
        if abs(lo[i] - lo_n[i]) > BOX or abs(hi[i] - hi_n[i]) > BOX:
            fail("%s: %s extent [%g, %g], expected [%g, %g]"
                 % (rel, axis, lo[i], hi[i], lo_n[i], hi_n[i]))
    tris = sum(len(idx) - 2 for _, _, idx in faces)
    if max_tris is not None and tris > max_tris:
        fail("%s: %d triangles, more than %d" % (rel, tris, max_tris))
    size = " x ".join("%g" % (hi[i] - lo[i]) for i in range(3))
    print("ok   %-22s %4d vertices %4d faces %4d triangles %2d shells  %s m  volume %.6f m^3"
          % (name + ".obj", len(v), len(faces), tris, len(parts), size, volume))
    return tris


def check_reproducible():
    with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
        for out in (a, b):
            r = subprocess.run([sys.executable, GENERATOR, "--out", out],
                               capture_output=True, text=True)
            if r.returncode != 0:
                fail("generator exited %d: %s" % (r.returncode, r.stderr.strip()))
                return
        made = sorted(f for f in os.listdir(a) if f.endswith(".obj"))
        want = sorted(n + ".obj" for n in NOMINAL)
        if made != want:
            fail("generator wrote %s, expected %s" % (made, want))
        if sorted(os.listdir(b)) != sorted(os.listdir(a)):
            fail("two runs of the generator wrote different files")
        for f in made:
            if not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False):
                fail("two runs of the generator differ on %s" % f)
            shipped = os.path.join(ASSETS, f)
            if not os.path.isfile(shipped) or not filecmp.cmp(
                    os.path.join(a, f), shipped, shallow=False):
                fail("assets/%s is not what the generator writes: run "
                     "python3 scripts/make_house_assets.py" % f)
    if not failures:
        print("ok   the generator reproduces assets/*.obj byte for byte")


def main():
    for name, spec in NOMINAL.items():
        check_asset(name, spec)
    check_reproducible()
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all asset checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
