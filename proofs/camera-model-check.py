"""Symbolic check of the identities in proofs/camera-model.md (needs sympy; not run by CI).

Run: python3 proofs/camera-model-check.py   -- prints one line per identity, each "0".
"""
from sympy import cos, diff, expand, simplify, sin, sqrt, symbols, tan

z, h, d, s, t = symbols("z h delta s t", real=True)
A = cos(h + d) * cos(h - d)
D = (tan(h + d) - tan(h - d)) / 2  # a = z D, eq. (4)
S = (tan(h + d) + tan(h - d)) / 2  # q_c - q = z S w, eq. (6)
b5 = z * tan(d) * sqrt(1 + S**2)  # eq. (5)
sp, sm = 1 / cos(h + d) ** 2, 1 / cos(h - d) ** 2
s0 = z * sin(h) * cos(h) / A


def zero(name, e):
    print(f"{name}: {simplify(e.rewrite(cos))}")


zero("A = cos^2 d - sin^2 h", A - (cos(d) ** 2 - sin(h) ** 2))
cone = expand((s * sin(h) + z * cos(h)) ** 2 - cos(d) ** 2 * (s**2 + t**2 + z**2))
zero("cone quadric", cone - (-A * (s - s0) ** 2 - cos(d) ** 2 * t**2 + z**2 * sin(d) ** 2 * cos(d) ** 2 / A))
zero("eq. (4) is exact", z * D - z * sin(d) * cos(d) / A)
zero("eq. (6) is exact", z * S - s0)
zero("eq. (5) excess", b5**2 / (z * sin(d) / sqrt(A)) ** 2 - 1 - tan(d) ** 2 * sin(h) ** 2 / A)
zero("da/dh", diff(z * D, h) - z * (sp - sm) / 2)
zero("da/dd", diff(z * D, d) - z * (sp + sm) / 2)
zero("d(zS)/dh", diff(z * S, h) - z * (sp + sm) / 2)
zero("d(zS)/dd", diff(z * S, d) - z * (sp - sm) / 2)
zero("db/dz", diff(b5, z) - b5 / z)
zero("db/dh", diff(b5, h) - z * tan(d) * S * (sp + sm) / (2 * sqrt(1 + S**2)))
zero("db/dd", diff(b5, d) - z * ((1 + tan(d) ** 2) * sqrt(1 + S**2) + tan(d) * S * (sp - sm) / (2 * sqrt(1 + S**2))))
