#!/usr/bin/env python3
"""Writes assets/parts/paper_set.yaml: the seven printed parts of kittwin's paper cell.

The paper (Rofalis et al. 2016, Fig. 11) shows seven 3D-printed parts but gives no drawings, so
these outlines are our own design following its description: No.3 and No.6 simple (a cylinder and
a rounded rectangle), No.4 and No.7 medium and similar to each other (two L shapes of nearly the
same proportions, so their Hu moments are close while their areas differ), No.1, No.2 and No.5
with detailed perimeters (teeth, scallops), No.2 and No.5 small. Footprints 45-96 mm, heights
20-35 mm, every minor width (what the gripper closes across) <= 85 mm.

Mass = footprint area x height x PLA density 1.24 g/cm^3 x 0.5 effective fill (typical FDM
print: 3 perimeters, 4 top/bottom layers, 20-30 % infill on parts this size).

Usage: tools/make_paper_parts.py [OUT]   (default assets/parts/paper_set.yaml)
"""
import math
import sys

PLA_G_PER_MM3 = 1.24e-3
FILL = 0.5
FRICTION = 0.45  # PLA on PLA / painted wood, dry: 0.35-0.5


def circle(r, n, cx=0.0, cy=0.0, start=0.0):
    return [(cx + r * math.cos(start + 2 * math.pi * k / n), cy + r * math.sin(start + 2 * math.pi * k / n))
            for k in range(n)]


def gear(r_root, r_tip, teeth, tip_frac=0.36, flank_frac=0.14):
    """Trapezoidal teeth: per tooth pitch, root land, rising flank, tip land, falling flank."""
    pts = []
    pitch = 2 * math.pi / teeth
    root_frac = 1.0 - tip_frac - 2 * flank_frac
    for k in range(teeth):
        a = k * pitch
        for f, r in ((0.0, r_root), (root_frac, r_root), (root_frac + flank_frac, r_tip),
                     (root_frac + flank_frac + tip_frac, r_tip)):
            pts.append((r * math.cos(a + f * pitch), r * math.sin(a + f * pitch)))
    return pts


def rounded_rect(w, h, r, n_arc=6):
    pts = []
    corners = [(w / 2 - r, h / 2 - r, 0.0), (-w / 2 + r, h / 2 - r, 0.5 * math.pi),
               (-w / 2 + r, -h / 2 + r, math.pi), (w / 2 - r, -h / 2 + r, 1.5 * math.pi)]
    for cx, cy, a0 in corners:
        for k in range(n_arc + 1):
            a = a0 + 0.5 * math.pi * k / n_arc
            pts.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    return pts


def l_shape(a, b, t):
    return [(0, 0), (a, 0), (a, t), (t, t), (t, b), (0, b)]


def scalloped_hexagon(r, notch_r, n_notch_pts=7):
    """A hexagon (corner radius r) with a semicircular notch in the middle of every side."""
    pts = []
    for k in range(6):
        a0 = math.pi / 6 + k * math.pi / 3
        a1 = a0 + math.pi / 3
        p0 = (r * math.cos(a0), r * math.sin(a0))
        p1 = (r * math.cos(a1), r * math.sin(a1))
        mx, my = (p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2
        ex, ey = (p1[0] - p0[0]), (p1[1] - p0[1])
        el = math.hypot(ex, ey)
        ux, uy = ex / el, ey / el
        pts.append(p0)
        # notch: semicircle centred at the side's midpoint, bulging inward
        for j in range(n_notch_pts + 1):
            th = math.pi * j / n_notch_pts
            c, s = math.cos(th), math.sin(th)
            # m - u nr cos(th) + n_in nr sin(th), inward normal n_in = (-uy, ux) (CCW ring)
            pts.append((mx - ux * notch_r * c - uy * notch_r * s,
                        my - uy * notch_r * c + ux * notch_r * s))
    return pts


def area(ring):
    return 0.5 * sum(ring[i][0] * ring[(i + 1) % len(ring)][1] - ring[(i + 1) % len(ring)][0] * ring[i][1]
                     for i in range(len(ring)))


def ccw(ring):
    return ring if area(ring) > 0 else list(reversed(ring))


def cw(ring):
    return ring if area(ring) < 0 else list(reversed(ring))


def fmt_ring(ring):
    return "[" + ", ".join("[%.2f, %.2f]" % (x + 0.0, y + 0.0) for x, y in ring) + "]"


PARTS = [
    dict(name="No.1", description="gear: 12 trapezoidal teeth, tip diameter 80 mm, root 66 mm, "
         "16 mm bore", outline=gear(33.0, 40.0, 12), holes=[circle(8.0, 24)], height=25.0, sym=False),
    dict(name="No.2", description="small sprocket: 10 teeth, tip diameter 46 mm, root 36 mm",
         outline=gear(18.0, 23.0, 10, tip_frac=0.30, flank_frac=0.15), holes=[], height=20.0, sym=False),
    dict(name="No.3", description="cylinder, diameter 85 mm (64-gon: sag 0.05 mm)", outline=circle(42.5, 64),
         holes=[], height=35.0, sym=True),
    dict(name="No.4", description="large L: legs 96 x 72 mm, 30 mm wide", outline=l_shape(96.0, 72.0, 30.0),
         holes=[], height=30.0, sym=False),
    dict(name="No.5", description="small scalloped hexagon: 48 mm across corners, a 5 mm-radius "
         "notch in every side", outline=scalloped_hexagon(24.0, 5.0, 6), holes=[], height=20.0, sym=False),
    dict(name="No.6", description="rounded rectangle 90 x 52 mm, 6 mm corner radius",
         outline=rounded_rect(90.0, 52.0, 6.0), holes=[], height=25.0, sym=False),
    dict(name="No.7", description="small L: legs 80 x 60 mm, 26 mm wide (close to No.4 scaled by "
         "0.83: similar Hu moments, 30 % less area)", outline=l_shape(80.0, 60.0, 26.0), holes=[],
         height=25.0, sym=False),
]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "assets/parts/paper_set.yaml"
    lines = [
        "# The seven printed parts of the paper cell (kittwin). GENERATED by",
        "# tools/make_paper_parts.py: edit that script, not this file. Outlines in millimetres in",
        "# each part's drawing frame (the loader moves the frame to the area centroid); holes are",
        "# through holes. mass_g = area x height x 1.24 g/cm^3 (PLA) x 0.5 effective fill.",
        "description: paper-like part set (Rofalis et al. 2016, Fig. 11), our own outlines",
        "parts:",
    ]
    for p in PARTS:
        outer = ccw(p["outline"])
        holes = [cw(h) for h in p["holes"]]
        a = area(outer) + sum(area(h) for h in holes)
        mass = a * p["height"] * PLA_G_PER_MM3 * FILL
        lines.append("  - name: \"%s\"" % p["name"])
        lines.append("    description: \"%s\"" % p["description"])
        lines.append("    height_mm: %.1f" % p["height"])
        lines.append("    mass_g: %.1f   # area %.0f mm^2" % (mass, a))
        lines.append("    friction: %.2f" % FRICTION)
        lines.append("    rotationally_symmetric: %s" % ("true" if p["sym"] else "false"))
        lines.append("    outline_mm: " + fmt_ring(outer))
        if holes:
            lines.append("    holes_mm:")
            for h in holes:
                lines.append("      - " + fmt_ring(h))
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", out)


if __name__ == "__main__":
    main()
