"""Reference tables of docs/theory.md §3.7, shared by the 2-D tests.

These are the converged values of two independent reference implementations
(Ursell–Tasai with 24–30 multipoles and Richardson-extrapolated Frank), printed
to four decimals in docs/theory.md §3.7 and copied here digit for digit.
"""
import numpy as np

#: Semicircle: KR, mu33, nu33, Abar3, mu22, nu22, Abar2 (mu = a/(rho A), nu = b/(rho A omega)).
SEMICIRCLE = np.array([
    [0.1, 1.4096, 1.7352, 0.1651, 1.1568, 0.0640, 0.0317],
    [0.2, 0.9875, 1.3753, 0.2940, 1.2822, 0.2501, 0.1254],
    [0.4, 0.7004, 0.9537, 0.4896, 1.1742, 0.7216, 0.4259],
    [0.6, 0.6145, 0.6962, 0.6275, 0.8116, 0.8958, 0.7118],
    [0.8, 0.5957, 0.5210, 0.7238, 0.5396, 0.8484, 0.9236],
    [1.0, 0.6050, 0.3965, 0.7892, 0.3820, 0.7472, 1.0835],
    [1.2, 0.6262, 0.3058, 0.8318, 0.2932, 0.6485, 1.2112],
    [1.5, 0.6649, 0.2117, 0.8652, 0.2259, 0.5266, 1.3644],
    [2.0, 0.7266, 0.1209, 0.8716, 0.1887, 0.3844, 1.5545],
])

#: Later, better-converged semicircle heave damping nu33 at KR (60 multipoles, 128/256 panels).
SEMICIRCLE_NU33_CONVERGED = {2.0: 0.12075, 2.5: 0.07287}

#: Lewis form H0 = 1.6, sigma = 0.92, roll about O with n4: K y_w, a33/rhoA, b33/(rhoA omega),
#: a22/rhoA, b22/(rhoA omega), a44/(rhoA y_w^2), b44/(rhoA y_w^2 omega).
LEWIS_TEST_VECTOR = np.array([
    [0.25, 1.4664, 1.7428, 0.8953, 0.1964, 0.1027, 0.0092],
    [0.5, 1.1241, 1.1632, 0.8034, 0.5380, 0.0944, 0.0195],
    [1.0, 1.0360, 0.5860, 0.3509, 0.6317, 0.0794, 0.0137],
    [1.5, 1.1075, 0.3141, 0.1649, 0.4959, 0.0780, 0.0065],
])
