"""Newmark integration: stationarity, rules, agreement with the exact periodic state."""
import pytest

import trackvib as tv
from trackvib.fem.assembly import default_domain
from trackvib.fem.newmark import StationarityError, integrate, newmark_model, rules
from trackvib.fem.periodic import harmonic_balance

TRACK = tv.preset("verification")


def _model(v, kappa, fac=2.0, Le=None):
    xb, xf = default_domain(TRACK, v)
    return newmark_model(TRACK, v, kappa, Le=Le, domain=(fac * xb, fac * xf))


@pytest.mark.parametrize("v,kappa,A", [(50.0, 0.2, 1e-3), (50.0, 0.2, 0.5), (93.0, 0.6, 0.3)])
def test_newmark_converges_to_periodic_state(v, kappa, A):
    """At the rules' time step within 0.3 %; halving dt at least halves the difference
    (second-order scheme), the periodic state being exact in time."""
    model = _model(v, kappa)
    hb = harmonic_balance(model, kappa, A)
    r1 = integrate(model, kappa, A)
    r2 = integrate(model, kappa, A, dt=r1.dt / 2)
    assert r1.stationary and r2.stationary
    e1 = abs(r1.rms_z / hb.rms_z - 1)
    e2 = abs(r2.rms_z / hb.rms_z - 1)
    assert e1 < 3e-3
    assert e2 < 1.5e-3 and (e2 < e1 / 2 or e2 < 2e-4)
    assert abs(r2.rms_u / hb.rms_u - 1) < 1.5e-3


def test_whole_number_of_steps_and_rules():
    r = rules(TRACK, 50.0, 0.2)
    assert r.dt_max <= 0.5 * r.Le_max / 50.0 + 1e-15            # Courant 0.5 for c = v
    assert r.dt_max <= 1.0 / 100 + 1e-15                        # 100 steps per vehicle period
    assert r.Le_max <= r.stiffness_wavelength / 10 + 1e-12
    assert r.Le_max <= r.flexural_wavelength / 5 + 1e-12
    model = _model(50.0, 0.2)
    res = integrate(model, 0.2, 0.01, max_periods=5, require_stationary=False)
    assert res.steps_per_period * res.dt == pytest.approx(r.period, rel=1e-12)
    assert res.dt <= r.dt_max


def test_no_variation_stays_quasistatic():
    model = _model(50.0, 0.3)
    res = integrate(model, 0.3, 0.0)
    assert res.stationary and res.rms_z < 1e-12 * abs(res.zbar)


def test_stationarity_not_reached_is_reported():
    model = _model(50.0, 2.0)
    with pytest.raises(StationarityError, match="stationary"):
        integrate(model, 2.0, 0.1, max_periods=3)
    res = integrate(model, 2.0, 0.1, max_periods=3, require_stationary=False)
    assert not res.stationary and res.periods == 3


def test_rule_violations():
    model = _model(50.0, 0.2)
    with pytest.raises(tv.ParameterError, match="dt = 0.5 s violates"):
        integrate(model, 0.2, 0.1, dt=0.5)
    with pytest.raises(tv.ParameterError, match="Le = 5 m violates"):
        newmark_model(TRACK, 50.0, 0.2, Le=5.0)
    with pytest.raises(tv.ParameterError, match="A must satisfy"):
        integrate(model, 0.2, 1.0)
    with pytest.raises(tv.ParameterError, match="kappa"):
        rules(TRACK, 50.0, 0.0)
