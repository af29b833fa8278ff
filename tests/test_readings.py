"""trackvib.readings: the readings of Tables 1-2 the book tests."""
import numpy as np
import pytest

import trackvib as tv
from trackvib import ParameterError, readings
from trackvib.quadrature import trapezoid_weights


@pytest.fixture(scope="module")
def track():
    return tv.preset("verification")


def test_discrete_sum_converges_to_the_integral(track):
    # an unnormalised sum on ever finer grids tends to the integral (the trapezoidal rule
    # in ln kappa converges faster than any power for this smooth integrand)
    errs = []
    for n in (3, 6, 12, 24):
        k = np.geomspace(1e-8, 1e3, n * 11 + 1)
        w = k * trapezoid_weights(np.log(k))
        errs.append(max(abs(e) for e in readings.discrete_sum_error(track, 50.0, 5.0, k, w)))
    assert all(b < a / 3 for a, b in zip(errs, errs[1:]))
    assert errs[-1] < 1e-4                                       # [%]


def test_discrete_sum_adds_the_fe_error(track):
    k = np.geomspace(1e-8, 1e3, 2001)
    w = k * trapezoid_weights(np.log(k))
    e0 = readings.discrete_sum_error(track, 50.0, 5.0, k, w)
    e1 = readings.discrete_sum_error(track, 50.0, 5.0, k, w, fe_error=(1.0, -2.0))
    assert 100 * ((1 + e1[0] / 100) / (1 + e0[0] / 100) - 1) == pytest.approx(1.0, rel=1e-9)
    assert 100 * ((1 + e1[1] / 100) / (1 + e0[1] / 100) - 1) == pytest.approx(-2.0, rel=1e-9)


def test_column_is_the_sum_of_each_grid(track):
    # the column computes sigma once per speed; each entry is discrete_sum_error on its own
    grids = readings.psam_grids()[::40]
    fe = [(0.5, -0.3), (1.0, 2.0)]
    labels, err = readings.unnormalised_column(track, (25.0, 93.0), 5.0, grids, fe)
    assert labels == [g[0] for g in grids] and err.shape == (len(grids), 2, 2)
    for i, (_, k, w) in enumerate(grids):
        for j, v in enumerate((25.0, 93.0)):
            alone = readings.discrete_sum_error(track, v, 5.0, k, w, fe[j])
            assert err[i, j] == pytest.approx(alone, rel=1e-12, abs=1e-12)


def test_discrete_sum_bad_grid(track):
    with pytest.raises(ParameterError, match="kappa"):
        readings.discrete_sum_error(track, 50.0, 5.0, [0.0, 1.0], [0.5, 0.5])


def test_psam_grids_integrate_a_known_function():
    # trapezoid in kappa integrates kappa exactly, trapezoid in ln kappa integrates 1/kappa
    for label, k, w in readings.psam_grids():
        assert np.all(w > 0), label
        if label.endswith("in ln kappa"):
            assert np.sum(w / k) == pytest.approx(np.log(k[-1] / k[0]), rel=1e-12), label
        else:
            assert np.sum(w * k) == pytest.approx((k[-1] ** 2 - k[0] ** 2) / 2, rel=1e-12), label


def test_pointload_error_falls_as_dx4(track):
    # the point-load sum is a trapezoidal rule with kinks in the third derivative: O(dx^4)
    e10 = readings.pointload_sigma_error(track, 50.0, 5.0, 1e-8, 10)
    e20 = readings.pointload_sigma_error(track, 50.0, 5.0, 1e-8, 20)
    assert e10[0] / e20[0] == pytest.approx(16.0, rel=0.25)


def test_pointload_bad_tol(track):
    with pytest.raises(ParameterError, match="tol"):
        readings.pointload_sigma_error(track, 50.0, 5.0, 1.5)


def test_explains_rule_can_fail():
    printed = np.array([0.5, -0.2, 0.3])
    assert readings.explains(printed + 0.05, printed)["explains"]
    out = readings.explains(-printed, printed)
    assert not out["explains"] and out["signs"] == 0
    assert not readings.explains(printed * 3, printed)["explains"]      # signs, but far
    with pytest.raises(ParameterError, match="shape"):
        readings.explains([1.0], printed)
