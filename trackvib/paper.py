"""The paper's printed numbers: data to compare against, never used as results.

Signs of the tables restored where the text of the paper available to us prints a minus
sign as a leading ``2``.
"""
from __future__ import annotations

__all__ = ["CRITICAL_VELOCITIES", "TABLE_V", "TABLE_VARIATION", "TABLE1", "TABLE2",
           "VERIFICATION_VCR"]

#: v_cr stated for the verification example (Section 3.1) [m/s]
VERIFICATION_VCR = 106.42

#: every critical velocity the paper states: (where, preset, EI [N m^2], v_cr [m/s])
CRITICAL_VELOCITIES = [
    ("Section 3.1, verification", "verification", None, 106.42),
    ("Fig. 9, EI = 1e5", "fig9", 1e5, 54.77),
    ("Fig. 9, EI = 1e7", "fig9", 1e7, 144.91),
    ("Fig. 9, EI = 1e9", "fig9", 1e9, 448.33),
    ("Fig. 10, EI = 1e5", "fig10", 1e5, 27.06),
    ("Fig. 10, EI = 1e7", "fig10", 1e7, 80.15),
    ("Fig. 10, EI = 1e9", "fig10", 1e9, 251.69),
]

#: row velocities [m/s] and column variation coefficients V of Tables 1-2
TABLE_V = [25.0, 50.0, 75.0, 100.0, 93.0]
TABLE_VARIATION = [0.01, 0.10, 0.20, 0.30, 0.40]

#: Table 1: relative error (%) of sigma_z, FE vs perturbation; rows as TABLE_V
TABLE1 = [
    [0.58, 1.15, 2.95, 6.20, 11.40],
    [-0.17, 0.49, 2.56, 6.32, 12.37],
    [0.19, 0.85, 2.91, 6.62, 12.39],
    [-0.39, -2.38, -8.12, -16.64, -25.86],
    [0.90, 0.79, 0.38, -0.70, -3.08],
]

#: Table 2: relative error (%) of sigma_u at x = 0, FE vs perturbation
TABLE2 = [
    [0.58, 1.15, 2.92, 6.13, 11.28],
    [-0.36, 0.20, 1.97, 5.18, 10.36],
    [0.07, 0.60, 2.27, 5.25, 9.91],
    [-0.31, -2.02, -6.83, -13.77, -21.17],
    [0.80, 0.70, 0.35, -0.58, -2.59],
]
