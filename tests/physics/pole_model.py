#!/usr/bin/env python3
"""pole_model.py SWEEP.csv ARRANGEMENT TURNS CURRENT_A RADIUS_MM LENGTH_MM OUTER_RADIUS_MM TOLERANCE

An oracle for `evmc forces sweep --core air` that shares nothing with the force model: a thin
solenoid is, outside itself, two magnetic poles of strength q = N I pi a^2 / L at its ends, and poles
attract or repel as mu0 q1 q2 / (4 pi r^2). Exact as a/r -> 0; at the gaps used here the finite
radius changes the force by well under 1 %. A helix also carries the current I along its length:
side by side, two such axial currents attract like two parallel wires of length L,
mu0 I^2 / (2 pi d) (sqrt(L^2 + d^2) - d); end to end they are on one line and exert no force.
Prints each row and exits 1 when one is off by more than TOLERANCE (relative) or has the wrong sign."""
import csv
import math
import sys

path, arrangement = sys.argv[1], sys.argv[2]
turns, current, a, length, outer, tol = (float(v) for v in sys.argv[3:9])
a, length, outer = a * 1e-3, length * 1e-3, outer * 1e-3
k = 1e-7  # mu0 / (4 pi), T m / A
q = turns * current * math.pi * a * a / length

def poles(centre):
    """(position, sign) of a coil's poles; the axis is z, north (+) at +L/2 for a positive current."""
    x, z = centre
    return [((x, z + length / 2), 1), ((x, z - length / 2), -1)]

def force_on_2(gap):
    if arrangement == "coaxial":
        c2 = (0.0, length + gap)
        along = (0.0, 1.0)
    else:  # edge: side by side, axis distance = both outer radii + gap
        c2 = (2 * outer + gap, 0.0)
        along = (1.0, 0.0)
    fx = fz = 0.0
    for (p1, s1) in poles((0.0, 0.0)):
        for (p2, s2) in poles(c2):
            dx, dz = p2[0] - p1[0], p2[1] - p1[1]
            r = math.hypot(dx, dz)
            f = k * s1 * s2 * q * q / r**3
            fx += f * dx
            fz += f * dz
    poles_N = fx * along[0] + fz * along[1]
    if arrangement == "coaxial":
        return poles_N
    d = c2[0]
    wires_N = -2 * k * current * current / d * (math.hypot(length, d) - d)
    return poles_N + wires_N

bad = 0
rows = list(csv.DictReader(open(path)))
if not rows:
    print("no rows"); sys.exit(1)
for row in rows:
    gap = float(row["gap_mm"]) * 1e-3
    got, want = float(row["force_N"]), force_on_2(gap)
    err = (got - want) / abs(want)
    ok = abs(err) <= tol and math.copysign(1, got) == math.copysign(1, want)
    print(f"{arrangement} gap {gap*1e3:g} mm: evmc {got:.6g} N, pole model {want:.6g} N, {err*100:+.3f} %{'' if ok else '  <-- off'}")
    bad += not ok
sys.exit(1 if bad else 0)
