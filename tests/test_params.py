"""Parameter objects: derived quantities (Eq. 45) and validation."""
import math

import pytest
from hypothesis import given, strategies as st
import numpy as np
from numpy.testing import assert_allclose

from trackvib import Beam, Field, Foundation, ParameterError, Track, Vehicle, preset
from trackvib.params import TRACK_PARAMETERS

POSITIVE = {"EI": Beam, "m": Beam, "kbar": Foundation, "m0": Vehicle, "omega0": Vehicle,
            "xc": Field, "sigma_k": Field}
NONNEGATIVE = {"G": Foundation, "zeta": Foundation, "beta": Foundation, "zeta0": Vehicle}


@pytest.mark.parametrize("ratio", [0.05, 0.3, 0.8])
def test_eq45_constants_are_fractions_of_critical_damping(ratio):
    """Independent route to Eq. (45): a damping ratio is what the free vibration shows.  The
    roots s of the characteristic polynomial mass s^2 + damping s + stiffness (numpy.roots)
    have |s| = undamped frequency and -Re s / |s| = damping ratio, for the vehicle
    (m0, c0, k0), the foundation's vertical part under a rigid beam (m, gamma, kbar) and its
    shear part at K = 1 rad/m (m, D K^2, G K^2)."""
    t = preset("verification").replace(zeta0=ratio, zeta=ratio, beta=ratio)
    for mass, damping, stiffness in ((t.m0, t.c0, t.k0), (t.m, t.gamma, t.kbar), (t.m, t.D, t.G)):
        s = np.roots([mass, damping, stiffness])
        assert_allclose(np.abs(s), math.sqrt(stiffness / mass), rtol=1e-12)
        assert_allclose(-s.real / np.abs(s), ratio, rtol=1e-12)
    assert_allclose(np.abs(np.roots([t.m0, t.c0, t.k0])), t.vehicle.omega0, rtol=1e-12)


def test_eq46_vehicle_is_critically_damped():
    """zeta0 = 1 (Eq. 46): the vehicle's characteristic polynomial has a double root at
    -omega0 (discriminant c0^2 - 4 m0 k0 = 0 to round-off)."""
    t = preset("verification")
    assert abs(t.c0 ** 2 - 4 * t.m0 * t.k0) <= 1e-12 * t.c0 ** 2
    assert_allclose(np.roots([t.m0, t.c0, t.k0]), [-t.vehicle.omega0] * 2, rtol=1e-6)


def test_paper_vehicle_numbers():
    """Eq. (46): m0 = 1000 kg, omega0 = 2 pi, zeta0 = 1 -> k0 = 4 pi^2 1e3, c0 = 4 pi 1e3."""
    t = preset("verification")
    assert_allclose(t.k0, 4 * math.pi ** 2 * 1e3, rtol=1e-14)
    assert_allclose(t.c0, 4 * math.pi * 1e3, rtol=1e-14)


@pytest.mark.parametrize("name,cls", POSITIVE.items())
@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf"), "1e7", True, None])
def test_positive_parameters_rejected(name, cls, bad):
    with pytest.raises(ParameterError, match=name):
        cls(**{name: bad})


@pytest.mark.parametrize("name,cls", NONNEGATIVE.items())
@pytest.mark.parametrize("bad", [-1e-12, -1.0, float("nan"), float("-inf")])
def test_nonnegative_parameters_rejected(name, cls, bad):
    with pytest.raises(ParameterError, match=name):
        cls(**{name: bad})


@pytest.mark.parametrize("name,cls", NONNEGATIVE.items())
def test_zero_allowed_where_physical(name, cls):
    assert getattr(cls(**{name: 0}), name) == 0.0


def test_gravity_and_components_validated():
    with pytest.raises(ParameterError, match="g"):
        Track(g=0.0)
    with pytest.raises(ParameterError, match="beam"):
        Track(beam=Foundation())


def test_replace_by_flat_name():
    t = preset("verification").replace(EI=2e6, G=0, g=9.80665, m0=500)
    assert (t.EI, t.G, t.g, t.m0) == (2e6, 0.0, 9.80665, 500.0)
    assert t.kbar == preset("verification").kbar
    with pytest.raises(ParameterError, match="unknown track parameter"):
        t.replace(E=1.0)
    with pytest.raises(ParameterError, match="EI"):
        t.replace(EI=-5)


def test_as_dict_round_trip():
    t = preset("fig10")
    d = t.as_dict()
    assert set(d) == set(TRACK_PARAMETERS)
    assert Track().replace(**d) == t


pos = st.floats(1e-3, 1e12, allow_nan=False, allow_infinity=False)
nonneg = st.floats(0, 1e12, allow_nan=False, allow_infinity=False)
ratio = st.floats(0, 10, allow_nan=False)


@given(EI=pos, m=pos, kbar=pos, G=nonneg, zeta=ratio, beta=ratio, m0=pos, omega0=pos, zeta0=ratio)
def test_vcr_is_the_minimum_phase_speed(EI, m, kbar, G, zeta, beta, m0, omega0, zeta0):
    """Eq. (15) by an independent route: v_cr is the minimum over K of the phase speed of free
    undamped waves, c(K) = sqrt((EI K^2 + G + kbar / K^2) / m), found here by a grid search
    (4000 points over two decades each side of the minimiser).  The grid misses the
    minimiser by at most half a step (ln 10 * 1e-3 in ln K), which changes c by a relative
    O(1e-6): the grid minimum lies in [v_cr, v_cr (1 + 1e-5)]."""
    t = Track().replace(EI=EI, m=m, kbar=kbar, G=G, zeta=zeta, beta=beta, m0=m0,
                        omega0=omega0, zeta0=zeta0)
    for value in (t.k0, t.c0, t.gamma, t.D):
        assert math.isfinite(value)
    K = (kbar / EI) ** 0.25 * 10.0 ** np.linspace(-2.0, 2.0, 4000)
    c = np.sqrt((EI * K ** 2 + G + kbar / K ** 2) / m)
    assert t.vcr * (1 - 1e-12) <= c.min() <= t.vcr * (1 + 1e-5)
