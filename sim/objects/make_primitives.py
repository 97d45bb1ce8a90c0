#!/usr/bin/env python3
"""Writes the outline object files of the library (sim/objects/*.xml, thesis §1.2.1).

Regenerate with `python3 sim/objects/make_primitives.py` from the repository root (standard
library only). It rewrites the files it owns (the OBJECTS below) and leaves the hand-written
silhouette objects (mpeg7_*.xml) alone. Units: metres, kg/m^3.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))

# Densities (kg/m^3) of the materials used, and a plausible friction against a rubber fingertip.
STEEL, ALUMINIUM, ABS, POM, WOOD, RUBBER, PINE, CARDBOARD = 7850, 2700, 1050, 1410, 700, 1150, 500, 300


def rect(w, h, cx=0.0, cy=0.0):
    return [(cx - w / 2, cy - h / 2), (cx + w / 2, cy - h / 2), (cx + w / 2, cy + h / 2), (cx - w / 2, cy + h / 2)]


def circle(r, n=48, cx=0.0, cy=0.0, start=0.0):
    return [(cx + r * math.cos(start + 2 * math.pi * i / n), cy + r * math.sin(start + 2 * math.pi * i / n)) for i in range(n)]


def ellipse(a, b, n=48):
    return [(a * math.cos(2 * math.pi * i / n), b * math.sin(2 * math.pi * i / n)) for i in range(n)]


def star(points, r_out, r_in):
    return [((r_out if i % 2 == 0 else r_in) * math.cos(math.pi * i / points + math.pi / 2),
             (r_out if i % 2 == 0 else r_in) * math.sin(math.pi * i / points + math.pi / 2)) for i in range(2 * points)]


def gear(teeth, r_root, r_tip, samples_per_tooth=4):
    """Trapezoidal teeth: root arc, flank, tip arc, flank."""
    ring = []
    pitch = 2 * math.pi / teeth
    for t in range(teeth):
        a0 = t * pitch
        for k, (fraction, r) in enumerate([(0.0, r_root), (0.35, r_root), (0.45, r_tip), (0.80, r_tip), (0.90, r_root)]):
            ring.append((r * math.cos(a0 + fraction * pitch), r * math.sin(a0 + fraction * pitch)))
    return ring


def rounded_rect(w, h, r, n=6):
    ring = []
    corners = [(w / 2 - r, -h / 2 + r, -math.pi / 2), (w / 2 - r, h / 2 - r, 0.0), (-w / 2 + r, h / 2 - r, math.pi / 2),
               (-w / 2 + r, -h / 2 + r, math.pi)]
    for cx, cy, a0 in corners:
        for k in range(n + 1):
            a = a0 + (math.pi / 2) * k / n
            ring.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    return ring


def arc(cx, cy, r, a0, a1, n):
    return [(cx + r * math.cos(a0 + (a1 - a0) * k / n), cy + r * math.sin(a0 + (a1 - a0) * k / n)) for k in range(n + 1)]


def clockwise(ring):
    return list(reversed(ring))


# --- thesis-like objects -----------------------------------------------------------------------

def allen_wrench():
    # A 6 mm hex key seen from above: long arm 100 mm, short arm 35 mm, bar 6 mm wide.
    w, long_arm, short_arm = 0.006, 0.100, 0.035
    return [(0, 0), (short_arm, 0), (short_arm, w), (w, w), (w, long_arm), (0, long_arm)], []


def floppy_disk():
    # 3.5 inch floppy: 90 x 94 mm, one chamfered corner, the shutter window and the write-protect hole.
    outline = [(0, 0), (0.090, 0), (0.090, 0.091), (0.087, 0.094), (0, 0.094)]
    shutter = clockwise(rect(0.012, 0.022, 0.045, 0.080))
    protect = clockwise(rect(0.004, 0.005, 0.006, 0.087))
    return outline, [shutter, protect]


def screwdriver():
    # Fluted handle 100 mm x 31 mm with a rounded butt, then a 6 mm shaft of 40 mm.
    n = 20
    top = []
    for k in range(n + 1):
        x = 0.012 + 0.088 * k / n
        top.append((x, 0.014 - 0.004 * (k / n) ** 2 + 0.0015 * math.cos(2 * math.pi * 6 * k / n)))
    bottom = [(x, -y) for x, y in top]
    butt = arc(0.012, 0.0, top[0][1], math.pi / 2, 3 * math.pi / 2, 8)[1:-1]
    outline = [(0.140, -0.003), (0.140, 0.003), (0.100, 0.003)] + top[::-1] + butt + bottom + [(0.100, -0.003)]
    return outline, []


def connector():
    # A mains-style plug: 40 x 30 mm body, two 4 mm prongs of 15 mm, a cable boot of 12 x 15 mm.
    return [(0, 0), (0.040, 0), (0.040, 0.008), (0.055, 0.008), (0.055, 0.012), (0.040, 0.012), (0.040, 0.018),
            (0.055, 0.018), (0.055, 0.022), (0.040, 0.022), (0.040, 0.030), (0, 0.030), (0, 0.021), (-0.015, 0.019),
            (-0.015, 0.011), (0, 0.009)], []


def open_end_wrench():
    # A combination spanner, 130 mm: a ring with a 12-gon hole at one end, an open jaw at the other.
    h = 0.006                       # half the handle width
    r_ring, r_jaw, jaw_x = 0.014, 0.014, 0.116
    mouth = 0.0055                  # half the jaw opening
    a = math.asin(h / r_ring)
    b = math.asin(h / r_jaw)
    tip = math.asin(mouth / r_jaw)
    outline = arc(0.0, 0.0, r_ring, a, 2 * math.pi - a, 24)                    # over the ring end
    outline += arc(jaw_x, 0.0, r_jaw, math.pi + b, 2 * math.pi - tip, 10)      # under the jaw head
    outline += [(jaw_x, -mouth), (jaw_x, mouth)]                               # the mouth
    outline += arc(jaw_x, 0.0, r_jaw, tip, math.pi - b, 10)                    # over the jaw head
    hole = clockwise(circle(0.0075, 12, 0.0, 0.0, start=math.pi / 12))
    return outline, [hole]


def toy_fish():
    # A wooden toy fish, 110 x 55 mm with an eye hole: a lens-shaped body and a forked tail.
    length, half_height = 0.080, 0.0275
    upper, lower = [], []
    n = 16
    for k in range(n + 1):
        x = length * k / n
        y = half_height * math.sin(math.pi * k / n) ** 0.8
        upper.append((x, y))
        lower.append((x, -y))
    tail = [(length + 0.030, -0.024), (length + 0.020, 0.0), (length + 0.030, 0.024)]
    neck = 0.006
    body_lower = [p for p in lower if p[0] < length - 0.012]
    body_upper = [p for p in upper if p[0] < length - 0.012]
    outline = body_lower + [(length - 0.006, -neck)] + tail + [(length - 0.006, neck)] + list(reversed(body_upper))[:-1]
    eye = clockwise(circle(0.004, 12, 0.018, 0.007))
    return outline, [eye]


def perforated_bracket():
    # A steel angle bracket seen flat: an L of 80 x 60 mm, 18 mm wide, three 6 mm holes.
    outline = [(0, 0), (0.080, 0), (0.080, 0.018), (0.018, 0.018), (0.018, 0.060), (0, 0.060)]
    holes = [clockwise(circle(0.003, 12, x, y)) for x, y in [(0.040, 0.009), (0.066, 0.009), (0.009, 0.044)]]
    return outline, holes


OBJECTS = [
    # name, description, thickness_m, density, friction, shape function
    ("allen_wrench", "a 6 mm hex key (Allen wrench), 100 x 35 mm, steel", 0.006, STEEL, 0.5, allen_wrench),
    ("floppy_disk", "a 3.5 inch floppy disk with its shutter window and write-protect hole", 0.0033, 750, 0.6, floppy_disk),
    ("screwdriver", "a screwdriver: fluted handle and a short shaft, 140 mm", 0.020, 900, 0.8, screwdriver),
    ("connector", "a mains plug: body, two prongs and a cable boot", 0.015, 1300, 0.7, connector),
    ("open_end_wrench", "a 144 mm combination spanner: a ring with a 12-gon hole and an open jaw", 0.004, STEEL, 0.5, open_end_wrench),
    ("toy_fish", "a wooden toy fish with an eye hole", 0.015, WOOD, 0.7, toy_fish),
    ("perforated_bracket", "a steel angle bracket with three holes", 0.003, STEEL, 0.5, perforated_bracket),
    ("square_50", "a 50 mm square plate, wood", 0.012, WOOD, 0.7, lambda: (rect(0.05, 0.05), [])),
    ("rectangle_80x40", "an 80 x 40 mm block, ABS", 0.015, ABS, 0.6, lambda: (rect(0.08, 0.04), [])),
    ("rectangle_100x25", "a 100 x 25 mm bar, aluminium", 0.008, ALUMINIUM, 0.5, lambda: (rect(0.10, 0.025), [])),
    ("rectangle_120x15", "a 120 x 15 mm ruler-like strip, POM", 0.005, POM, 0.5, lambda: (rect(0.12, 0.015), [])),
    ("rectangle_60x40", "a 60 x 40 mm eraser-like block, rubber", 0.020, RUBBER, 1.0, lambda: (rect(0.06, 0.04), [])),
    ("rounded_slot_plate", "a 90 x 45 mm rounded plate with a 40 x 8 mm slot, aluminium", 0.005, ALUMINIUM, 0.5,
     lambda: (rounded_rect(0.09, 0.045, 0.008), [clockwise(rounded_rect(0.040, 0.008, 0.0039, 4))])),
    ("disk_40", "a 40 mm disk, steel", 0.010, STEEL, 0.5, lambda: (circle(0.020), [])),
    ("disk_70", "a 70 mm disk, pine", 0.020, PINE, 0.7, lambda: (circle(0.035, 64), [])),
    ("ring_60", "a ring of 60 mm with a 30 mm hole, ABS", 0.010, ABS, 0.6, lambda: (circle(0.030, 48), [clockwise(circle(0.015, 32))])),
    ("washer_40", "a 40 mm washer with a 17 mm hole, steel", 0.003, STEEL, 0.5, lambda: (circle(0.020, 48), [clockwise(circle(0.0085, 32))])),
    ("hex_nut", "a hexagon 40 mm across flats with a 20 mm hole, steel", 0.012, STEEL, 0.5,
     lambda: (circle(0.040 / math.sqrt(3), 6), [clockwise(circle(0.010, 32))])),
    ("ellipse_80x50", "an 80 x 50 mm ellipse, wood", 0.015, WOOD, 0.7, lambda: (ellipse(0.040, 0.025, 48), [])),
    ("triangle_80", "an equilateral triangle of 80 mm side, ABS", 0.010, ABS, 0.6,
     lambda: (circle(0.080 / math.sqrt(3), 3, start=math.pi / 2), [])),
    ("l_shape", "an L of 80 x 60 mm, 20 mm arms, wood", 0.015, WOOD, 0.7,
     lambda: ([(0, 0), (0.08, 0), (0.08, 0.02), (0.02, 0.02), (0.02, 0.06), (0, 0.06)], [])),
    ("t_shape", "a T of 90 x 70 mm, 20 mm bars, ABS", 0.012, ABS, 0.6,
     lambda: ([(-0.01, 0), (0.01, 0), (0.01, 0.05), (0.045, 0.05), (0.045, 0.07), (-0.045, 0.07), (-0.045, 0.05), (-0.01, 0.05)], [])),
    ("u_shape", "a U of 70 x 60 mm, 15 mm walls, wood", 0.015, WOOD, 0.7,
     lambda: ([(0, 0), (0.07, 0), (0.07, 0.06), (0.055, 0.06), (0.055, 0.015), (0.015, 0.015), (0.015, 0.06), (0, 0.06)], [])),
    ("h_shape", "an H of 70 x 70 mm, 15 mm bars, aluminium", 0.006, ALUMINIUM, 0.5,
     lambda: ([(0, 0), (0.015, 0), (0.015, 0.0275), (0.055, 0.0275), (0.055, 0), (0.07, 0), (0.07, 0.07), (0.055, 0.07),
               (0.055, 0.0425), (0.015, 0.0425), (0.015, 0.07), (0, 0.07)], [])),
    ("cross", "a plus sign of 80 mm, 20 mm arms, ABS", 0.010, ABS, 0.6,
     lambda: ([(-0.01, -0.04), (0.01, -0.04), (0.01, -0.01), (0.04, -0.01), (0.04, 0.01), (0.01, 0.01), (0.01, 0.04),
               (-0.01, 0.04), (-0.01, 0.01), (-0.04, 0.01), (-0.04, -0.01), (-0.01, -0.01)], [])),
    ("c_clip", "a C: a 270 degree annular sector, 70 mm, POM", 0.008, POM, 0.5,
     lambda: (arc(0, 0, 0.035, math.radians(45), math.radians(315), 24) + arc(0, 0, 0.022, math.radians(315), math.radians(45), 18), [])),
    ("star_5", "a five-point star of 90 mm, wood", 0.012, WOOD, 0.7, lambda: (star(5, 0.045, 0.019), [])),
    ("star_6", "a six-point star of 70 mm, ABS", 0.010, ABS, 0.6, lambda: (star(6, 0.035, 0.020), [])),
    ("gear_12", "a 12-tooth spur gear of 70 mm with a 12 mm bore, POM", 0.010, POM, 0.5,
     lambda: (gear(12, 0.029, 0.035), [clockwise(circle(0.006, 24))])),
    ("gear_20", "a 20-tooth gear of 90 mm with four lightening holes and a bore, aluminium", 0.006, ALUMINIUM, 0.5,
     lambda: (gear(20, 0.040, 0.045), [clockwise(circle(0.005, 12))] +
              [clockwise(circle(0.008, 12, 0.022 * math.cos(a), 0.022 * math.sin(a))) for a in (0.0, math.pi / 2, math.pi, 1.5 * math.pi)])),
]


def numbers(ring):
    return "  ".join(f"{x:.6f} {y:.6f}" for x, y in ring)


def signed_area(ring):
    return 0.5 * sum(ring[i][0] * ring[(i + 1) % len(ring)][1] - ring[(i + 1) % len(ring)][0] * ring[i][1] for i in range(len(ring)))


def main():
    for name, description, thickness, density, friction, make in OBJECTS:
        outline, holes = make()
        if signed_area(outline) < 0:
            outline = list(reversed(outline))
        lines = [f'<!-- Generated by make_primitives.py (python3 sim/objects/make_primitives.py); edit the script, not this file. -->',
                 f'<object name="{name}" description="{description}" thickness_m="{thickness:g}" density_kg_m3="{density:g}" friction="{friction:g}">',
                 f'  <outline>{numbers(outline)}</outline>']
        lines += [f'  <hole>{numbers(hole)}</hole>' for hole in holes]
        lines.append('</object>')
        with open(os.path.join(HERE, name + ".xml"), "w") as f:
            f.write("\n".join(lines) + "\n")
    print(f"wrote {len(OBJECTS)} object files to {HERE}")


if __name__ == "__main__":
    main()
