"""Property-based robustness: wide physical inputs give finite results or a clean error."""
import contextlib
import io
import math

import numpy as np
import pytest
from hypothesis import given, strategies as st

from trackvib import DecayError, ParameterError, Track, preset, roots, u_bar
from trackvib.dispersion import free_wave_frequencies
from trackvib.fem.elements import shape_functions
from trackvib.field import S_KK, S_KK_moving
from trackvib.frequency_integral import sigma_bar_quad
from trackvib.volterra import chain
from trackvib.cli import main

logu = lambda lo, hi: st.floats(lo, hi).map(lambda e: 10.0 ** e)
tracks = st.builds(
    lambda EI, m, kbar, G, zeta, beta, m0, omega0, zeta0: Track().replace(
        EI=EI, m=m, kbar=kbar, G=G, zeta=zeta, beta=beta, m0=m0, omega0=omega0, zeta0=zeta0),
    EI=logu(3, 11), m=logu(0, 5), kbar=logu(3, 10),
    G=st.one_of(st.just(0.0), logu(2, 9)), zeta=st.one_of(st.just(0.0), st.floats(0.001, 2.0)),
    beta=st.one_of(st.just(0.0), st.floats(0.001, 2.0)), m0=logu(0, 5), omega0=logu(-1, 3),
    zeta0=st.floats(0.0, 3.0))


@given(track=tracks, frac=st.floats(0.0, 3.0), x=st.lists(st.floats(-1e3, 1e3), min_size=1, max_size=5))
def test_quasistatic_finite_or_clean_error(track, frac, x):
    v = frac * track.vcr
    try:
        u = u_bar(track, v, x)
    except DecayError as err:
        # only legitimate without damping at or above v_cr
        assert track.gamma == 0.0 and track.D == 0.0 and frac >= 0.99, str(err)
        assert "v_cr" in str(err)
        return
    assert np.all(np.isfinite(u))
    if frac < 0.9 and 0.0 in x:           # below v_cr the track deflects downward under the load
        assert u[x.index(0.0)] < 0


@given(track=tracks, v=st.floats(0, 1e3), om=st.floats(-1e4, 1e4))
def test_roots_finite_or_clean_error(track, v, om):
    try:
        K = roots(track, v, om)
    except DecayError:
        assert track.gamma == 0.0      # undamped vertically: free waves exist at some omega
        return
    assert np.all(np.isfinite(K))


@pytest.mark.slow                        # 60 command-line runs, ~3.5 s
@given(value=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=5)),
       name=st.sampled_from(["EI", "kbar", "G", "m", "zeta", "beta", "m0", "omega0", "zeta0", "g"]))
def test_cli_never_tracebacks(value, name):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["vcr", f"--{name}", str(value), "--json"])
    out, err = out.getvalue(), err.getvalue()
    if code == 0:
        assert math.isfinite(float(out.split(":")[1].strip(" }\n")))
    else:
        assert code == 2 and name in err and "Traceback" not in err


def test_unconverged_frequency_integral_warns():
    """An integral that did not converge is never a silent number (issue 6)."""
    import pytest
    from trackvib import preset
    from trackvib.spectra import sigma_bar
    with pytest.warns(RuntimeWarning, match="did not reach tol"):
        sz, su, info = sigma_bar(preset("verification"), 50.0, 5.0, rule={"max_iter": 0, "tol": 1e-15},
                                 return_info=True)
    assert info["unconverged_panels"] > 0 and np.isfinite(sz).all()
    _, _, info = sigma_bar(preset("verification"), 50.0, 5.0, return_info=True)
    assert info["unconverged_panels"] == 0



TRACK = preset("verification")
NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize("call, name", [
    (lambda: S_KK(NAN, 5.0), "kappa"),
    (lambda: S_KK_moving([1.0, INF], 50.0, 5.0), "omega"),
    (lambda: sigma_bar_quad(TRACK, 50.0, 5.0, spectrum="printed"), "spectrum"),
    (lambda: sigma_bar_quad(TRACK, 50.0, 5.0, x=NAN), "x"),
    (lambda: free_wave_frequencies(TRACK, [0.1, NAN], 50.0), "K"),
    (lambda: free_wave_frequencies(TRACK, 0.1, -1.0), "v"),
    (lambda: chain(TRACK, NAN, [[0.1, 0.2]]), "v"),
    (lambda: shape_functions(0.1, 1.0, deriv=4), "deriv"),
], ids=["S_KK", "S_KK_moving", "quad spectrum", "quad x", "free waves K", "free waves v",
        "chain", "shape functions"])
def test_bad_input_is_named(call, name):
    # bad input: a ParameterError naming the parameter, never a silent NaN
    with pytest.raises(ParameterError, match=name):
        call()
