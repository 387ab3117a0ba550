#!/usr/bin/env python3
"""Writes data/dumbbell.off: the generator's dumbbell (Sample_shape::dumbbell: two spheres of
radius 0.35 centred at z = -0.7 and 0.7, joined by a bar of radius 0.12) as a closed triangle
mesh of revolution, 32 vertices per ring, 3008 faces oriented outward; the same mesh as the
dumbbell of test/test_mesh.cpp. Run from the repository's root: python3 data/make_dumbbell.py"""
import math

R, r, c = 0.35, 0.12, 0.7
neck = c - math.sqrt(R * R - r * r)
SEGMENTS = 32


def sphere_piece(centre, radius, z0, z1, steps):
    a = math.acos(max(-1.0, min(1.0, (z0 - centre) / radius)))
    b = math.acos(max(-1.0, min(1.0, (z1 - centre) / radius)))
    return [(radius * math.sin(a + t / steps * (b - a)), centre + radius * math.cos(a + t / steps * (b - a)))
            for t in range(steps + 1)]


def cylinder_piece(radius, z0, z1, steps):
    return [(radius, z0 + t / steps * (z1 - z0)) for t in range(steps + 1)]


meridian = []
for piece in (sphere_piece(-c, R, -c - R, -neck, 20), cylinder_piece(r, -neck, neck, 8),
              sphere_piece(c, R, neck, c + R, 20)):
    meridian += piece if not meridian else piece[1:]
P, S = len(meridian), SEGMENTS
points = [(0.0, 0.0, meridian[0][1])]
for k in range(1, P - 1):
    for j in range(S):
        angle = 2.0 * math.pi * j / S
        points.append((meridian[k][0] * math.cos(angle), meridian[k][0] * math.sin(angle), meridian[k][1]))
points.append((0.0, 0.0, meridian[-1][1]))
top = len(points) - 1


def ring(k, j):
    return 1 + (k - 1) * S + j % S


faces = [(0, ring(1, j + 1), ring(1, j)) for j in range(S)]
for k in range(1, P - 2):
    for j in range(S):
        faces.append((ring(k, j), ring(k, j + 1), ring(k + 1, j + 1)))
        faces.append((ring(k, j), ring(k + 1, j + 1), ring(k + 1, j)))
faces += [(top, ring(P - 2, j), ring(P - 2, j + 1)) for j in range(S)]

with open("data/dumbbell.off", "w") as out:
    out.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
    for p in points:
        out.write("%.17g %.17g %.17g\n" % p)
    for f in faces:
        out.write("3 %d %d %d\n" % f)
