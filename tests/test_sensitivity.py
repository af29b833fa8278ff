"""The stored near-critical / V = 0.01 computations (book/data/sensitivity.json) are what
the code computes now: one point of each part is recomputed and compared."""
import numpy as np
import pytest

import trackvib as tv
from trackvib import sensitivity as sens

TRACK, FIELD = tv.preset("verification"), tv.preset_field("verification")


@pytest.fixture(scope="module")
def data():
    return sens.load()


@pytest.mark.slow
def test_stored_speed_scan_point(data):
    s = data["speed_scan"]
    i, j = s["speeds"].index(100.0), s["Vs"].index(0.2)
    ez, eu = sens.rows_vs_speed(TRACK, FIELD, [100.0], [0.2], n=s["n"])
    assert ez[0, 0] == pytest.approx(s["err_z"][i, j], rel=1e-6)
    assert eu[0, 0] == pytest.approx(s["err_u"][i, j], rel=1e-6)


def test_stored_amplitude_scan_point(data):
    s = data["amplitude_scan"]
    k = s["A"].index(0.3)
    ez, eu = sens.row_vs_amplitude(TRACK, FIELD, s["v"], [0.3], n=s["n"])
    assert ez[0] == pytest.approx(s["err_z"][k], rel=1e-6)
    assert eu[0] == pytest.approx(s["err_u"][k], rel=1e-6)


@pytest.mark.slow
def test_stored_paper_rules_point(data):
    c = data["column_v001"]
    i = c["speeds"].index(50.0)
    ez, eu = sens.paper_rules_column(TRACK, FIELD, [50.0], "linear interpolation", n=c["n"])
    stored = c["variants"]["linear interpolation"]
    assert ez[0] == pytest.approx(stored["err_z"][i], rel=1e-6)
    assert eu[0] == pytest.approx(stored["err_u"][i], rel=1e-6)


def test_crossings_of_a_known_curve():
    """Roots of sin on a fine grid, against pi and 2 pi; no crossing outside the range."""
    x = np.linspace(0.5, 7.0, 651)
    r = sens.crossings(x, np.sin(x), 0.0)
    assert r == pytest.approx([np.pi, 2 * np.pi], abs=1e-4)
    assert sens.crossings(x, np.sin(x), 2.0) == []
    assert sens.crossings([0.0, 1.0], [1.0, 3.0], 2.0) == [0.5]


def test_unknown_variation_is_refused():
    with pytest.raises(tv.ParameterError, match="variation"):
        sens.paper_rules_column(TRACK, FIELD, [50.0], "cubic")
