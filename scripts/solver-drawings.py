#!/usr/bin/env python3
"""The drawings of docs/solver-writer.md, and the check that what they show is what the code does.

    python3 scripts/solver-drawings.py --bin build/stripview --drawing sheave -o sheave.svg
    python3 scripts/solver-drawings.py --bin build/stripview --check      # ctest docs.solver_frames

Nothing here is drawn from numbers of its own: the body types and poses are the demo's
(`stripview demo --frames 1 -o demo.csv`: its driver sheave pair and its first pin pair, the pins
moved into their pair's frame), and every outline is a mesh that `stripview export --ascii`
wrote for a small run made of them (plates at rest, twisted, bent and carrying a field). So a
change to the meshes, the poses or the kinematics changes the drawings, and `--check` fails
where the page's words (a sheave's origin and cone, the facing sheave, the pin pair, the plate's
axes, g per unit p) stop being true.

Drawings (--drawing): plate, sheave, pins, field. Plain Python 3 (no numpy): the script runs in
CI where only Debian's python3 is sure to be.
"""

import argparse
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

# The small run's plates (field "stress" in MPa): what each shows.
TWIST = 0.35          # rad, phi0 = phi1: the plate turned about its axis
BEND = 0.2            # du0 = BEND, du1 = -BEND: the plate bowed along its thickness
FIELD = (0.0, 60.0, 20.0, -40.0)  # f0 g0 f1 g1 of the field plate, MPa and MPa per unit p
SPACING = 0.03        # m between the plates along x (they are drawn each at its own place)


# ---------------------------------------------------------------------------------------------
# Quaternions (w, x, y, z), as the results format stores them.
def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def qconj(q):
    return (q[0], -q[1], -q[2], -q[3])


def qrot(q, v):
    w = qmul(qmul(q, (0.0,) + tuple(v)), qconj(q))
    return w[1:]


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


# ---------------------------------------------------------------------------------------------
# The numbers from the code.
def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"solver-drawings: {' '.join(cmd)} failed ({p.returncode}): {p.stderr.strip()}")
    return p.stdout


def demo_facts(binary, folder):
    """The demo's first plate type, driver sheave type and pin type (CSV header lines) and the
    frame-0 poses of its driver sheave pair and first pin pair."""
    path = os.path.join(folder, "demo.csv")
    run([binary, "demo", "--frames", "1", "-o", path])
    plate_types, body_types, poses, in_bodies = [], [], {}, False
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if line.startswith("# plate_type,") and not line.startswith("# plate_type,name,"):
                plate_types.append(line[2:])
            elif line.startswith("# body_type,") and not line.startswith("# body_type,name,"):
                body_types.append(line[2:].split(","))
            elif line.startswith("frame_time,body,"):
                in_bodies = True
                cols = line.split(",")
            elif in_bodies and line and not line.startswith("#"):
                row = dict(zip(cols, line.split(",")))
                poses.setdefault(int(row["type"]), []).append(
                    (tuple(float(row[c]) for c in "xyz"), tuple(float(row["q" + c]) for c in "wxyz")))
    kinds = [t[2] for t in body_types]
    sheave, pin = kinds.index("sheave"), kinds.index("pin")
    return {"plate_type": plate_types[0], "sheave_type": body_types[sheave], "pin_type": body_types[pin],
            "sheaves": poses[sheave][:2], "pins": poses[pin][:2]}


def scene_csv(facts, path):
    """The small run: five plates along x and the demo's bodies, written as a CSV."""
    pt = facts["plate_type"].split(",")
    l = float(pt[2])
    # (phi, du0, du1, f0 g0 f1 g1) per plate: rest, twisted, bent, field.
    plates = [(0, 0, 0, (0, 0, 0, 0)), (TWIST, 0, 0, (0, 0, 0, 0)), (0, BEND, -BEND, (0, 0, 0, 0)), (0, 0, 0, FIELD)]
    lines = ["# field,stress,MPa", "# " + facts["plate_type"], "# " + ",".join(facts["sheave_type"]),
             "# " + ",".join(facts["pin_type"]),
             "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1"]
    for i, (phi, du0, du1, f) in enumerate(plates):
        cx = SPACING * i
        lines.append(",".join(str(v) for v in (0, i, 0, cx - l / 2, 0, 0, cx + l / 2, 0, 0, phi, phi, du0, du1) + f))
    lines.append("frame_time,body,type,x,y,z,qw,qx,qy,qz")
    body = 0
    for position, q in facts["sheaves"]:  # body types 0 (sheave) and 1 (pin) of this run
        lines.append(",".join(str(v) for v in (0, body, 0) + position + q))
        body += 1
    # The pins in their pair's frame: the first pin's pose undone for both.
    q0 = facts["pins"][0][1]
    for _, q in facts["pins"]:
        lines.append(",".join(str(v) for v in (0, body, 1, 0, 0, 0) + qmul(qconj(q0), q)))
        body += 1
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return l


def read_vtp(path):
    """Points, normals, triangles, the cell ids (plate or body) and point arrays of one block."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    def numbers(el):
        return [float(v) for v in el.text.split()]
    arrays = {}
    for el in piece.iter("DataArray"):
        arrays[el.get("Name")] = numbers(el)
    pts = arrays["Points"]
    nrm = arrays["Normals"]
    points = [tuple(pts[i:i + 3]) for i in range(0, len(pts), 3)]
    normals = [tuple(nrm[i:i + 3]) for i in range(0, len(nrm), 3)]
    conn, offs = [int(v) for v in arrays["connectivity"]], [int(v) for v in arrays["offsets"]]
    tris, start = [], 0
    for o in offs:
        tris.append(tuple(conn[start:o]))
        start = o
    ids = [int(v) for v in arrays.get("plate", arrays.get("body", []))]
    return {"points": points, "normals": normals, "tris": tris, "ids": ids, "arrays": arrays}


def parts(block):
    """Vertex indices and triangles of each plate or body of a block."""
    out = {}
    for t, i in zip(block["tris"], block["ids"]):
        out.setdefault(i, []).append(t)
    return {i: {"tris": ts, "verts": sorted({v for t in ts for v in t})} for i, ts in out.items()}


def field_curve(binary, l, length, n=97):
    """(p, f) along the field plate's axis, from `stripview deform` (the CPU core the shader is
    checked against)."""
    import json
    xs = [-length / 2 + length * i / (n - 1) for i in range(n)]
    f0, g0, f1, g1 = FIELD
    request = {"l": l, "state": {"A": [-l / 2, 0, 0], "B": [l / 2, 0, 0], "phi0": 0, "phi1": 0, "du0": 0, "du1": 0,
                                 "f0": f0, "g0": g0, "f1": f1, "g1": g1}, "points": [[x, 0, 0] for x in xs]}
    p = subprocess.run([binary, "deform"], input=json.dumps(request), capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"solver-drawings: stripview deform failed ({p.returncode}): {p.stderr.strip()}")
    return [(x / l + 0.5, f) for x, f in zip(xs, json.loads(p.stdout)["field"])]


def export(binary, folder, facts):
    csv = os.path.join(folder, "scene.csv")
    l = scene_csv(facts, csv)
    vtm = os.path.join(folder, "scene.vtm")
    run([binary, "export", csv, "-o", vtm, "--ascii", "--zoom", "1", "--tessellation", "coarse"])
    root = ET.parse(vtm).getroot()
    blocks = {}
    for ds in root.iter("DataSet"):
        blocks[ds.get("name")] = read_vtp(os.path.join(folder, ds.get("file")))
    return l, blocks


# ---------------------------------------------------------------------------------------------
# The check: each sentence of docs/solver-writer.md that the code decides, as an assertion.
class Checker:
    def __init__(self):
        self.failed = 0

    def that(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        self.failed += 0 if ok else 1


def check(binary, facts, l, blocks):
    c = Checker()
    st = facts["sheave_type"]
    a, ri, ro, rh, hl = (float(v) for v in st[3:8])
    pin_len = float(facts["pin_type"][3])
    outline = [float(v) for v in facts["pin_type"][4:]]
    thick = max(outline[0::2])
    sheaves, pins, plates = blocks["sheaves"], blocks["pins"], blocks["plates"]
    sp, pp, plp = parts(sheaves), parts(pins), parts(plates)

    # Sheaves: origin on the axis where the working face meets the inner radius; the face
    # recedes by tan(a) per metre of radius, facing +z in the sheave's frame; the facing
    # sheave is the same type turned by pi about x.
    for j, (position, q) in enumerate(facts["sheaves"]):
        face_err, hub_top, faces = 0.0, -1e9, 0
        for v in sp[j]["verts"]:
            local = qrot(qconj(q), sub(sheaves["points"][v], position))
            n = qrot(qconj(q), sheaves["normals"][v])
            r = math.hypot(local[0], local[1])
            if n[2] > 0.5 and ri - 1e-9 <= r <= ro + 1e-9 and abs(n[2] - math.cos(a)) < 1e-4:
                faces += 1
                face_err = max(face_err, abs(local[2] + (r - ri) * math.tan(a)))
            hub_top = max(hub_top, local[2])
        c.that(faces > 0 and face_err < 2e-7,
               f"sheave {j}: working face z = -(r - inner) tan(a) in its frame ({faces} vertices, off by {face_err:.1e} m)")
        c.that(abs(hub_top - hl) < 2e-7, f"sheave {j}: the hub reaches z = +hub_length ({hub_top:.6g} m)")
        axis = qrot(q, (0, 0, 1))
        c.that(abs(axis[2]) > 1 - 1e-9 and math.hypot(position[0], position[1]) < 1e-12,
               f"sheave {j} of the demo: axis along the chain's z (world z {axis[2]:+.0f}), origin on the pulley axis")
    (p0, q0), (p1, q1) = facts["sheaves"]
    rel = qmul(qconj(q0), q1)
    c.that(abs(abs(rel[1]) - 1) < 1e-9, "the demo's facing sheave: the first's orientation turned by pi about its x axis")
    c.that(qrot(q0, (0, 0, 1))[2] > 0 and qrot(q1, (0, 0, 1))[2] < 0 and p0[2] < p1[2],
           "the demo's sheave pair: the first below the groove facing +z, the facing one above facing -z")

    # Pins: the outline's rolling face at x = 0 (the joint), its back at +thickness; extruded
    # over z = -length/2 .. length/2; the pair's second pin turned by pi about y.
    for j in range(2):
        xs = [pins["points"][v][0] for v in pp[2 + j]["verts"]]
        zs = [pins["points"][v][2] for v in pp[2 + j]["verts"]]
        lo, hi = (0, thick) if j == 0 else (-thick, 0)
        c.that(abs(min(xs) - lo) < 1e-7 and abs(max(xs) - hi) < 1e-7,
               f"pin {j} of the pair: x over {min(xs) * 1e3:.3f} .. {max(xs) * 1e3:.3f} mm (rolling face at the joint x = 0)")
        c.that(abs(min(zs) + pin_len / 2) < 1e-7 and abs(max(zs) - pin_len / 2) < 1e-7,
               f"pin {j}: z over -length/2 .. length/2 ({pin_len * 1e3:.1f} mm)")
    rel = qmul(qconj(facts["pins"][0][1]), facts["pins"][1][1])
    c.that(abs(abs(rel[2]) - 1) < 1e-6, f"the demo's pin pair: the second pin is the first turned by pi about its y (q = {rel[0]:.2g}, {rel[1]:.2g}, {rel[2]:.2g}, {rel[3]:.2g})")

    # Plates: axis x from A (p = 0) to B (p = 1), height y, thickness z; twist turns y to z;
    # the bending deflection is along z; g0, g1 are derivatives per unit p.
    pt = [float(v) for v in facts["plate_type"].split(",")[2:]]
    length, height, thickness = pt[1], pt[2], pt[3]
    rest = [plates["points"][v] for v in plp[0]["verts"]]
    ext = [(min(p[k] for p in rest), max(p[k] for p in rest)) for k in range(3)]
    c.that(all(abs(lo + s / 2) < 1e-7 and abs(hi - s / 2) < 1e-7 for (lo, hi), s in zip(ext, (length, height, thickness))),
           f"rest plate: x over the length {length * 1e3:.1f} mm, y the height {height * 1e3:.1f} mm, z the thickness {thickness * 1e3:.1f} mm")
    err = 0.0
    for v0, v1 in zip(plp[0]["verts"], plp[1]["verts"]):
        x, y, z = plates["points"][v0]
        t = plates["points"][v1]
        want = (x + SPACING, y * math.cos(TWIST) - z * math.sin(TWIST), y * math.sin(TWIST) + z * math.cos(TWIST))
        err = max(err, max(abs(p - q) for p, q in zip(t, want)))
    c.that(err < 1e-7, f"twisted plate (phi0 = phi1 = {TWIST}): turned about +x, y towards z (off by {err:.1e} m)")
    mid = [plates["points"][v] for v in plp[2]["verts"] if abs(plates["points"][v][0] - 2 * SPACING) < 0.05 * l]
    want = l * BEND / 4  # u(1/2) = L (du0 H1 + du1 H3) at p = 1/2
    got = sum(p[2] for p in mid) / len(mid)
    c.that(abs(got - want) < 1e-6, f"bent plate (du0 = {BEND}, du1 = {-BEND}): the middle moves {got * 1e3:.3f} mm along +z (L du0 / 4 = {want * 1e3:.3f})")
    f0, g0, f1, g1 = FIELD
    stress = plates["arrays"]["stress [MPa]"]
    hermite = lambda p: f0 * (1 - 3 * p * p + 2 * p ** 3) + g0 * (p - 2 * p * p + p ** 3) + f1 * (3 * p * p - 2 * p ** 3) + g1 * (p ** 3 - p * p)
    err, n = 0.0, 0
    for v in plp[3]["verts"]:
        p = min(1.0, max(0.0, (plates["points"][v][0] - 3 * SPACING) / l + 0.5))
        err, n = max(err, abs(stress[v] - hermite(p))), n + 1
    c.that(err < 1e-3 and n > 20, f"field plate: f(p) = f0 H0 + g0 H1 + f1 H2 + g1 H3 with g per unit p at {n} vertices (off by {err:.1e} MPa)")
    curve = field_curve(binary, l, length)
    err = max(abs(f - hermite(min(1.0, max(0.0, p)))) for p, f in curve)
    c.that(err < 1e-9, f"stripview deform: the same f(p), g per unit p, at {len(curve)} points (off by {err:.1e} MPa)")
    return c.failed


# ---------------------------------------------------------------------------------------------
# Drawings: orthographic views of the exported triangles, painted back to front, flat shaded.
class Svg:
    def __init__(self, width, height):
        self.w, self.h, self.items = width, height, []

    def add(self, s):
        self.items.append(s)

    def text(self, x, y, s, size=13, anchor="start", colour="#222", style=""):
        s = s.replace("&", "&amp;").replace("<", "&lt;")
        self.add(f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" text-anchor="{anchor}" fill="{colour}"{style}>{s}</text>')

    def line(self, a, b, colour="#222", width=1.2, dash=None, arrow=False):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        m = f' marker-end="url(#arrow{colour[1:]})"' if arrow else ""
        if arrow and colour not in self._markers():
            self.markers.add(colour)
        self.add(f'<line x1="{a[0]:.1f}" y1="{a[1]:.1f}" x2="{b[0]:.1f}" y2="{b[1]:.1f}" stroke="{colour}" stroke-width="{width}"{d}{m}/>')

    def _markers(self):
        if not hasattr(self, "markers"):
            self.markers = set()
        return self.markers

    def dot(self, p, r=3.5, colour="#222"):
        self.add(f'<circle cx="{p[0]:.1f}" cy="{p[1]:.1f}" r="{r}" fill="{colour}"/>')

    def polyline(self, pts, colour="#222", width=1.5, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        self.add('<polyline fill="none" stroke="%s" stroke-width="%s"%s points="%s"/>' % (
            colour, width, d, " ".join(f"{x:.1f},{y:.1f}" for x, y in pts)))

    def write(self, path):
        defs = "".join(
            f'<marker id="arrow{c[1:]}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse">'
            f'<path d="M0,0 L10,5 L0,10 z" fill="{c}"/></marker>' for c in sorted(self._markers()))
        with open(path, "w", encoding="utf-8") as f:
            f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.w}" height="{self.h}" '
                    f'viewBox="0 0 {self.w} {self.h}" font-family="DejaVu Sans, sans-serif">\n'
                    f'<defs>{defs}</defs><rect width="100%" height="100%" fill="white"/>\n')
            f.write("\n".join(self.items) + "\n</svg>\n")


class View:
    """World (m) to the picture (px): `right` and `up` world axes, `lo`..`hi` their range shown
    in the box (x, y, w, h) at one scale."""

    def __init__(self, right, up, lo, hi, box):
        self.r, self.u = right, up
        self.toward = (right[1] * up[2] - right[2] * up[1], right[2] * up[0] - right[0] * up[2],
                       right[0] * up[1] - right[1] * up[0])
        x, y, w, h = box
        self.s = min(w / (hi[0] - lo[0]), h / (hi[1] - lo[1]))
        self.ox = x + (w - self.s * (hi[0] - lo[0])) / 2 - self.s * lo[0]
        self.oy = y + h - (h - self.s * (hi[1] - lo[1])) / 2 + self.s * lo[1]

    def __call__(self, p):
        return (self.ox + self.s * dot(p, self.r), self.oy - self.s * dot(p, self.u))


def paint(svg, view, block, tris, colour=(150, 160, 175), clip=None, inside=False):
    """The triangles facing the viewer, far to near, shaded by their normal (`inside`: those
    facing away too, what a cut-open part shows of its inner side)."""
    pts, nrm = block["points"], block["normals"]
    faces = []
    for t in tris:
        n = tuple(sum(nrm[v][k] for v in t) / 3 for k in range(3))
        facing = dot(n, view.toward)
        if inside:
            facing = abs(facing)
        if facing <= 0:
            continue
        depth = sum(dot(pts[v], view.toward) for v in t) / 3
        faces.append((depth, facing, t))
    faces.sort()
    c = f' clip-path="url(#{clip})"' if clip else ""
    svg.add(f"<g{c}>")
    for _, facing, t in faces:
        k = 0.55 + 0.45 * facing
        fill = "#%02x%02x%02x" % tuple(min(255, int(ch * k)) for ch in colour)
        p = " ".join("%.1f,%.1f" % view(pts[v]) for v in t)
        svg.add(f'<polygon points="{p}" fill="{fill}" stroke="{fill}" stroke-width="0.4" stroke-linejoin="round"/>')
    svg.add("</g>")


def axes(svg, origin, dirs, labels, colours, size=55):
    for d, name, col in zip(dirs, labels, colours):
        end = (origin[0] + size * d[0], origin[1] + size * d[1])
        svg.line(origin, end, col, 2, arrow=True)
        svg.text(end[0] + 6 * d[0] + (4 if d[0] >= 0 else -4), end[1] + 6 * d[1] + 5, name, 13,
                 "start" if d[0] >= -0.1 else "end", col, ' font-weight="bold"')


RED, GREEN, BLUE = "#c0392b", "#1e8449", "#2457a6"


def drawing_plate(facts, l, blocks, out):
    pl = blocks["plates"]
    pp = parts(pl)
    pt = [float(v) for v in facts["plate_type"].split(",")[2:]]
    length, height, thickness = pt[1], pt[2], pt[3]
    svg = Svg(900, 420)
    svg.text(20, 26, "A plate in its object frame (the plate type's numbers, as stripview meshes it)", 15, style=' font-weight="bold"')
    # Front view: x right, y up.
    box = (30, 50, 480, 300)
    lo, hi = (-0.6 * length - 0.002, -0.75 * height), (0.6 * length + 0.002, 0.75 * height)
    v = View((1, 0, 0), (0, 1, 0), lo, hi, box)
    paint(svg, v, pl, pp[0]["tris"])
    o = v((0, 0, 0))
    A, B = v((-l / 2, 0, 0)), v((l / 2, 0, 0))
    svg.line(A, B, "#555", 1, dash="4 3")
    for p, name in ((A, "A (p = 0)"), (B, "B (p = 1)")):
        svg.dot(p, 4, RED)
        svg.text(p[0], p[1] + 20, name, 12, "middle", RED)
    yb = v((0, -0.62 * height, 0))[1]
    svg.line((A[0], yb), (B[0], yb), "#222", 1, arrow=True)
    svg.line((B[0], yb), (A[0], yb), "#222", 1, arrow=True)
    svg.text(o[0], yb + 17, f"pitch l = {l * 1e3:.1f} mm (between the pin contact lines)", 12, "middle")
    axes(svg, o, ((1, 0), (0, -1)), ("x", "y (height)"), (RED, GREEN))
    svg.text(box[0], box[1] + box[3] + 40, f"seen from +z: length {length * 1e3:.1f} mm along x, height {height * 1e3:.1f} mm along y", 12)
    # End view, seen from +x: the rest section and the twisted plate's, y right, z up.
    box = (520, 50, 300, 300)
    r = 0.85 * height
    v = View((0, 1, 0), (0, 0, 1), (-r, -r), (r, r), box)
    paint(svg, v, pl, pp[0]["tris"], (200, 205, 212))
    shifted = dict(pl, points=[(p[0] - SPACING, p[1], p[2]) for p in pl["points"]])
    paint(svg, v, shifted, pp[1]["tris"], (120, 140, 175))
    o = v((0, 0, 0))
    axes(svg, o, ((1, 0), (0, -1)), ("y (height)", "z (thickness)"), (GREEN, BLUE), 120)
    tip = (o[0] + 125 * math.cos(TWIST), o[1] - 125 * math.sin(TWIST))
    svg.line(o, tip, "#555", 1, dash="4 3")
    svg.add(f'<path d="M{o[0] + 110:.1f},{o[1]:.1f} A110,110 0 0 0 {o[0] + 110 * math.cos(TWIST):.1f},{o[1] - 110 * math.sin(TWIST):.1f}" '
            f'fill="none" stroke="#222" stroke-width="1.2" marker-end="url(#arrow222222)"/>')
    svg._markers().add("#222222")
    svg.text(o[0] + 10, o[1] - 105, f"twisted: phi0 = phi1 = {TWIST} rad", 12)
    svg.text(box[0], box[1] + box[3] + 40, "seen from +x (along the chord): a twist phi > 0", 12)
    svg.text(box[0], box[1] + box[3] + 56, "turns y towards z (right-handed about x)", 12)
    svg.write(out)


def drawing_sheave(facts, l, blocks, out):
    sh = blocks["sheaves"]
    sp = parts(sh)
    a, ri, ro, rh, hl = (float(v) for v in facts["sheave_type"][3:8])
    (p0, q0), (p1, q1) = facts["sheaves"]
    svg = Svg(900, 500)
    svg.text(20, 26, "The demo's driver sheave pair, cut by the plane y = 0 (seen from -y; one half)", 15, style=' font-weight="bold"')
    box = (40, 60, 820, 330)
    zs = [sh["points"][k][2] for k in range(len(sh["points"]))]
    zlo, zhi = min(zs) - 0.01 * ro, max(zs) + 0.01 * ro
    v = View((1, 0, 0), (0, 0, 1), (-0.05 * ro, zlo), (1.08 * ro, zhi), box)
    svg.add(f'<clipPath id="half"><rect x="{v((0, 0, 0))[0] - 8:.1f}" y="{box[1]}" width="{box[2]}" height="{box[3]}"/></clipPath>')
    # The near half (y < 0) left out: its triangles would hide the groove's profile.
    for j, colour in ((0, (150, 160, 175)), (1, (175, 160, 150))):
        far = [t for t in sp[j]["tris"] if all(sh["points"][k][1] >= -1e-9 for k in t)]
        paint(svg, v, sh, far, colour, "half", inside=True)
    for j, (position, q) in enumerate(facts["sheaves"]):
        o = v(position)
        z = qrot(q, (0, 0, 1))
        svg.dot(o, 4.5, RED)
        axes(svg, o, ((1, 0), (0, -z[2])), ("x", "z"), (RED, BLUE), 45)
        name = "fixed sheave: q = (1, 0, 0, 0)" if j == 0 else "facing sheave: q = (0, 1, 0, 0), pi about x"
        mid = v((0, 0, 0.5 * (p0[2] + p1[2])))
        label = (v((ri, 0, 0))[0] + 60, mid[1] + (30 if j == 0 else -22))
        svg.line((label[0] - 4, label[1] - 4), o, RED, 0.8)
        svg.text(label[0], label[1], f"origin of the {name}", 12, "start", RED)
        # Where the working face starts and ends, and its angle.
        s = -1 if z[2] < 0 else 1
        start = v((ri, 0, position[2]))
        end = v((ro, 0, position[2] - s * (ro - ri) * math.tan(a)))
        svg.line(start, end, "#000", 2.2)
        svg.line(start, v((ro, 0, position[2])), "#555", 1, dash="4 3")
        svg.dot(start, 3, "#000")
        rr = 90
        ang = math.atan2(-(end[1] - start[1]), end[0] - start[0])
        sweep = 1 if s > 0 else 0
        svg.add(f'<path d="M{start[0] + rr:.1f},{start[1]:.1f} A{rr},{rr} 0 0 {sweep} {start[0] + rr * math.cos(ang):.1f},{start[1] - rr * math.sin(ang):.1f}" fill="none" stroke="#222" stroke-width="1"/>')
        svg.text(start[0] + rr + 8, start[1] + (s * 16), f"cone half angle a = {math.degrees(a):.0f}° ({a:.4g} rad)", 12)
    mid = v((0, 0, 0.5 * (p0[2] + p1[2])))
    svg.line((mid[0], mid[1]), (box[0] + box[2], mid[1]), "#888", 1, dash="8 4")
    svg.text(box[0] + box[2], mid[1] - 6, "groove plane", 12, "end", "#666")
    svg.text(v((ri, 0, 0))[0], box[1] + box[3] + 22, f"inner radius {ri * 1e3:.1f} mm", 12, "middle")
    svg.text(v((ro, 0, 0))[0], box[1] + box[3] + 22, f"outer radius {ro * 1e3:.1f} mm", 12, "end")
    svg.text(v((rh, 0, 0))[0], box[1] + box[3] + 38, f"hub radius {rh * 1e3:.1f} mm, hub length {hl * 1e3:.1f} mm (to z = +hub length)", 12, "start")
    svg.text(40, box[1] + box[3] + 64, "In its own frame a sheave's working face starts at the inner radius at z = 0 and recedes to", 12)
    svg.text(40, box[1] + box[3] + 80, "z = -(r - inner) tan a: the face looks towards +z, the V of the groove opens outward.", 12)
    svg.write(out)


def drawing_pins(facts, l, blocks, out):
    pn = blocks["pins"]
    pp = parts(pn)
    outline = [float(v) for v in facts["pin_type"][4:]]
    t, h = max(outline[0::2]), max(outline[1::2]) - min(outline[1::2])
    rel = qmul(qconj(facts["pins"][0][1]), facts["pins"][1][1])
    svg = Svg(900, 400)
    svg.text(20, 26, "The demo's rocker pin pair at a joint, in the first pin's frame (seen from +z)", 15, style=' font-weight="bold"')
    box = (60, 50, 460, 290)
    v = View((1, 0, 0), (0, 1, 0), (-2.4 * t, -0.75 * h), (2.4 * t, 0.75 * h), box)
    for j, colour in ((2, (150, 160, 175)), (3, (175, 160, 150))):
        paint(svg, v, pn, pp[j]["tris"], colour)
    o = v((0, 0, 0))
    svg.line((o[0], box[1] + 8), (o[0], box[1] + box[3] - 8), "#888", 1, dash="6 4")
    svg.dot(o, 4.5, RED)
    axes(svg, (o[0], o[1]), ((1, 0), (0, -1)), ("x (pin 0)", "y"), (RED, GREEN), 95)
    axes(svg, (o[0], o[1] + 8), ((-1, 0),), ("x (pin 1)",), ("#8e44ad",), 95)
    svg.text(v((0.5 * t, 0, 0))[0], box[1] + 16, "pin 0", 13, "middle")
    svg.text(v((-0.5 * t, 0, 0))[0], box[1] + 16, "pin 1", 13, "middle")
    svg.text(o[0], box[1] + box[3] + 18, "the joint: rolling faces at x = 0, on the plates' A and B", 12, "middle")
    x0 = 560
    lines = [
        "Pin 0: its outline from x = 0 (the rolling face,",
        f"at the joint) back to x = {t * 1e3:.1f} mm, y across",
        f"({h * 1e3:.1f} mm), extruded along z over +-length/2.",
        "",
        "Pin 1: the same type at the same position,",
        "turned by pi about pin 0's y axis:",
        f"q1 = q0 (0, 0, 1, 0); here ({rel[0]:.0f}, {rel[1]:.0f}, {rel[2]:.0f}, {rel[3]:.0f}).",
        "Its x points back along the chain; the two",
        "rolling faces touch at the joint.",
        "",
        "q0: x along the chain at the joint, z along",
        "the pulley axis (the plates' thickness),",
        "tilted about x where the sheaves spread.",
    ]
    for i, s in enumerate(lines):
        svg.text(x0, 80 + 19 * i, s, 13)
    svg.write(out)


def drawing_field(facts, l, blocks, out):
    length = float(facts["plate_type"].split(",")[3])
    f0, g0, f1, g1 = FIELD
    pts = blocks["field_curve"]
    svg = Svg(900, 440)
    svg.text(20, 26, "A field along a plate: f0, f1 the values at A and B, g0, g1 its derivatives per unit p", 15, style=' font-weight="bold"')
    box = (80, 70, 560, 300)
    svg.add(f'<clipPath id="plot"><rect x="{box[0]}" y="{box[1]}" width="{box[2]}" height="{box[3]}"/></clipPath>')
    pmin, pmax = (-length / l / 2 + 0.5), (length / l / 2 + 0.5)
    fmin, fmax = -5, 45
    sx = box[2] / (pmax - pmin)
    sy = box[3] / (fmax - fmin)
    P = lambda p, f: (box[0] + sx * (p - pmin), box[1] + box[3] - sy * (f - fmin))
    svg.add(f'<rect x="{box[0]}" y="{box[1]}" width="{box[2]}" height="{box[3]}" fill="none" stroke="#999"/>')
    for f in range(0, 45, 10):
        y = P(0, f)[1]
        svg.line((box[0] - 4, y), (box[0] + box[2], y), "#e5e5e5", 1)
        svg.text(box[0] - 8, y + 4, str(f), 11, "end")
    for p in (0, 0.25, 0.5, 0.75, 1):
        x = P(p, 0)[0]
        svg.line((x, box[1]), (x, box[1] + box[3] + 4), "#e5e5e5" if 0 < p < 1 else "#999", 1)
        svg.text(x, box[1] + box[3] + 18, f"{p:g}", 11, "middle")
        svg.text(x, box[1] + box[3] + 34, f"{(p - 0.5) * l * 1e3:+.2f}".replace("+0.00", "0"), 11, "middle", "#666")
    svg.text(box[0] + box[2] + 8, box[1] + box[3] + 18, "p", 12)
    svg.text(box[0] + box[2] + 8, box[1] + box[3] + 34, "x, mm", 12, "start", "#666")
    svg.text(box[0] - 50, box[1] - 10, "stress, MPa", 12)
    for p, f, g, name in ((0, f0, g0, "g0"), (1, f1, g1, "g1")):
        d = 0.22
        a, b = P(p - d, f - g * d), P(p + d, f + g * d)
        svg.add(f'<line x1="{a[0]:.1f}" y1="{a[1]:.1f}" x2="{b[0]:.1f}" y2="{b[1]:.1f}" stroke="{RED}" stroke-width="1.5" stroke-dasharray="6 4" clip-path="url(#plot)"/>')
        svg.dot(P(p, f), 4, RED)
        tx, ty = P(p + (0.1 if p == 0 else -0.27), f + g * (0.1 if p == 0 else -0.27))
        svg.text(tx + (8 if p == 0 else -8), ty + (14 if p == 0 else 16), f"slope {name} = {g:g} MPa per unit p", 12, "start" if p == 0 else "end", RED)
    svg.polyline([P(p, f) for p, f in pts], BLUE, 2.2)
    svg.text(*P(0, f0 - 3), "f0", 12, "middle", RED)
    svg.text(*P(1, f1 - 3), "f1", 12, "middle", RED)
    x0 = 670
    lines = [
        "The curve: the field as stripview",
        "evaluates it (stripview deform).",
        "",
        "f(p) = f0 H0 + g0 H1",
        "       + f1 H2 + g1 H3 (Hermite)",
        "p = x / l + 1/2: 0 at A, 1 at B;",
        "the ends hold f0 and f1.",
        "",
        "g = df/dp, in the field's unit:",
        "from df/dx (MPa/m): g = l df/dx.",
        "A linear field: g0 = g1 = f1 - f0.",
        "",
        f"Here f0 = {f0:g}, g0 = {g0:g}, f1 = {f1:g},",
        f"g1 = {g1:g}; l = {l * 1e3:.1f} mm.",
    ]
    for i, s in enumerate(lines):
        svg.text(x0, 90 + 19 * i, s, 12.5)
    svg.write(out)


DRAWINGS = {"plate": drawing_plate, "sheave": drawing_sheave, "pins": drawing_pins, "field": drawing_field}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=os.environ.get("STRIPVIEW_BIN", "build/stripview"))
    ap.add_argument("--drawing", choices=sorted(DRAWINGS))
    ap.add_argument("-o", "--output")
    ap.add_argument("--check", action="store_true", help="check the page's facts against the code")
    args = ap.parse_args()
    if not args.check and not (args.drawing and args.output):
        ap.error("--check, or --drawing NAME -o FILE.svg")
    with tempfile.TemporaryDirectory() as folder:
        facts = demo_facts(args.bin, folder)
        l, blocks = export(args.bin, folder, facts)
        if args.check:
            failed = check(args.bin, facts, l, blocks)
            print(f"solver-drawings: {'all facts hold' if not failed else f'{failed} facts fail'}")
            sys.exit(1 if failed else 0)
        if args.drawing == "field":
            blocks["field_curve"] = field_curve(args.bin, l, float(facts["plate_type"].split(",")[3]))
        DRAWINGS[args.drawing](facts, l, blocks, args.output)


if __name__ == "__main__":
    main()
