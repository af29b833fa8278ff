"""P-SAM: single harmonics against the perturbation method, domain doubling, the sigma
integral, and the rms / table command-line interface."""
import json
import math

import numpy as np
import pytest
from scipy.integrate import quad

import trackvib as tv
from trackvib import cli
from trackvib.domain_doubling import domain_doubling
from trackvib.fem.discretisation import default_domain
from trackvib.fem.periodic import harmonic_balance
from trackvib.frf import frf
from trackvib.psam import (amplitude_for, periodic_model, sigma, single_harmonic, spectrum_kk,
                           placement)

TRACK = tv.preset("verification")
FIELD = tv.preset_field("verification")


@pytest.mark.parametrize("v", [25.0, 50.0, 75.0, 93.0, 100.0])
@pytest.mark.parametrize("kappa", [0.02, 0.2, 0.8, 2.5])
def test_small_amplitude_matches_perturbation(v, kappa):
    """A -> 0: FE rms vs the closed-form first-order rms, <= 0.2 % (issue 4)."""
    r = single_harmonic(TRACK, v, kappa, 1e-4)
    assert abs(r["rms_z"] / r["rms_z_first_order"] - 1) <= 2e-3
    assert abs(r["rms_u"] / r["rms_u_first_order"] - 1) <= 2e-3


@pytest.mark.parametrize("v,kappa", [(50.0, 0.2), (100.0, 0.1)])
def test_small_amplitude_newmark(v, kappa):
    r = single_harmonic(TRACK, v, kappa, 1e-4, method="newmark")
    assert r["stationary"]
    assert abs(r["rms_z"] / r["rms_z_first_order"] - 1) <= 2e-3
    assert abs(r["rms_u"] / r["rms_u_first_order"] - 1) <= 2e-3


@pytest.mark.parametrize("method,v,kappa,A", [
    pytest.param(m, v, kappa, A, marks=[pytest.mark.slow] if (m, v) == ("newmark", 100.0) else [])
    for v, kappa, A in [(50.0, 0.2, 0.4), (100.0, 0.5, 0.3), (25.0, 1.5, 0.5)]
    for m in ("periodic", "newmark")])      # newmark at 100 m/s: ~4 s (the fast tier skips it)
def test_domain_doubling(method, v, kappa, A):
    """Doubling the FE domain changes the stationary rms by <= 0.1 % (issue 4)."""
    d = domain_doubling(TRACK, v, kappa, A, method)
    xb, xf = default_domain(TRACK, v, 1e-6 if method == "periodic" else 1e-7)
    f = 1.0 if method == "periodic" else 2.0
    assert d["domain"] == pytest.approx((f * xb, f * xf), rel=1e-12)
    assert abs(d["rms_z_change"]) <= 1e-3
    assert abs(d["rms_u_change"]) <= 1e-3


def test_domain_doubling_measures_a_short_domain():
    # the check can fail: on a domain a tenth as long, doubling it changes the rms
    xb, xf = default_domain(TRACK, 50.0, 1e-6)
    r1 = single_harmonic(TRACK, 50.0, 0.2, 0.4, domain=(xb / 10, xf / 10))
    r2 = single_harmonic(TRACK, 50.0, 0.2, 0.4, domain=(xb / 5, xf / 5), Le=r1["Le"])
    assert abs(r2["rms_z"] / r1["rms_z"] - 1) > 1e-3 or abs(r2["rms_u"] / r1["rms_u"] - 1) > 1e-3


def test_mesh_convergence():
    v, kappa, A = 100.0, 0.3, 1e-4
    hz, _ = frf(TRACK, v, kappa * v)
    ref = abs(hz) * TRACK.kbar * A / math.sqrt(2)
    errs = [abs(single_harmonic(TRACK, v, kappa, A, Le=Le)["rms_z"] / ref - 1)
            for Le in (1.0, 0.5, 0.25)]
    assert errs[1] < errs[0] / 3 and errs[2] < errs[1] / 3


def test_harmonic_truncation_converged():
    model = periodic_model(TRACK, 50.0, 0.2)
    r = harmonic_balance(model, 0.2, 0.5)
    r2 = harmonic_balance(model, 0.2, 0.5, H=r.H + 4)
    assert r2.rms_z == pytest.approx(r.rms_z, rel=1e-8)
    assert r2.rms_u == pytest.approx(r.rms_u, rel=1e-8)


def test_second_order_growth():
    """The FE-perturbation difference is even in A (second order): doubling A
    quadruples it, to within the A^4 terms."""
    d = []
    for A in (0.05, 0.1):
        r = single_harmonic(TRACK, 50.0, 0.2, A)
        d.append(r["rms_z"] / r["rms_z_first_order"] - 1)
    assert d[1] / d[0] == pytest.approx(4.0, rel=0.05)


def test_sigma_of_perturbation_against_quad():
    v = 50.0
    *_, sz, su, _, _ = placement(TRACK, v, FIELD, 8)
    Hz = lambda k: abs(frf(TRACK, v, k * v)[0]) ** 2
    ref = math.sqrt(2 * quad(lambda k: spectrum_kk(k, FIELD) * Hz(k), 0, np.inf,
                             limit=400, epsabs=0, epsrel=1e-10)[0]) / FIELD.sigma_k
    assert sz == pytest.approx(ref, rel=1e-4)


def test_sigma_small_V_and_convergence():
    r = sigma(TRACK, 75.0, FIELD, 0.01, n=6)
    assert abs(r.err_z) < 0.2 and abs(r.err_u) < 0.2
    r = sigma(TRACK, 75.0, FIELD, 0.3, n=6)
    # n and 2n wavenumbers agree to 0.1 % of sigma
    assert abs(r.err_z - r.err_z_half) < 0.1 and abs(r.err_u - r.err_u_half) < 0.1


def test_amplitude_conventions():
    """What the conventions mean, measured on the harmonic itself: with "variance" the
    relative stiffness A cos(kappa x) has the variance V^2 of the random field (its mean
    square over a period), with "amplitude" its peak is V."""
    x = np.linspace(0.0, 2 * np.pi, 4096, endpoint=False)           # one period, exact mean
    for V in (0.01, 0.3):
        assert np.mean((amplitude_for(V, "variance") * np.cos(x)) ** 2) == pytest.approx(V ** 2, rel=1e-12)
        assert np.max(amplitude_for(V, "amplitude") * np.cos(x)) == pytest.approx(V, rel=1e-12)
    with pytest.raises(tv.ParameterError, match="A = 1.13"):        # sqrt(2) * 0.8 = 1.131
        amplitude_for(0.8, "variance")
    with pytest.raises(tv.ParameterError, match="convention"):
        amplitude_for(0.1, "rms")


def test_bad_input():
    for kw, msg in (({"A": 1.0}, "A must satisfy"), ({"A": -0.1}, "A must satisfy"),
                    ({"kappa": 0.0}, "kappa"), ({"kappa": -2.0}, "kappa"), ({"v": 0.0}, "v must")):
        args = dict(v=50.0, kappa=0.2, A=0.1) | kw
        with pytest.raises(tv.ParameterError, match=msg):
            single_harmonic(TRACK, args["v"], args["kappa"], args["A"])


def test_cli_rms_json(capsys):
    assert cli.main(["rms", "--v", "50", "--kappa", "0.2", "--amplitude", "0.01", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"rms_z", "rms_u", "rms_z_first_order", "rms_u_first_order", "harmonics"}
    assert isinstance(out["harmonics"], int) and out["harmonics"] >= 2
    lib = single_harmonic(TRACK, 50.0, 0.2, 0.01)          # the CLI prints the library's values
    for key in ("rms_z", "rms_u", "rms_z_first_order", "rms_u_first_order"):
        assert out[key] == lib[key], key
    # independent route to the first-order values: the FE solution at small A (0.2 %, issue 4)
    assert out["rms_z"] == pytest.approx(out["rms_z_first_order"], rel=2e-3)
    assert out["rms_u"] == pytest.approx(out["rms_u_first_order"], rel=2e-3)


@pytest.mark.parametrize("argv,msg", [
    (["--amplitude", "1.0"], "A must satisfy"),
    (["--kappa", "-1"], "kappa"),
    (["--method", "newmark", "--dt", "1"], "violates the discretisation rules"),
    (["--Le", "50"], "violates the discretisation rules"),
])
def test_cli_rms_bad_input(capsys, argv, msg):
    base = {"--v": "50", "--kappa": "0.2", "--amplitude": "0.1"}
    args = ["rms"]
    for k, val in base.items():
        if k not in argv:
            args += [k, val]
    assert cli.main(args + argv) == 2
    err = capsys.readouterr().err
    assert msg in err and "Traceback" not in err and err.count("\n") == 1


def test_cli_table_format(capsys, monkeypatch):
    """Output structure of ``table`` (the numerics are tested above; a fake grid keeps
    this fast and lets the test see that rows and columns are not transposed)."""
    import trackvib.results as results
    ez = np.arange(25.0).reshape(5, 5)
    monkeypatch.setattr(results, "table_grid", lambda *a, **k: (ez, -ez, None))
    assert cli.main(["table", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    from trackvib.paper import TABLE2
    assert out["v"] == [25, 50, 75, 100, 93] and out["V"] == [0.01, 0.1, 0.2, 0.3, 0.4]
    assert out["ours"] == (-ez).tolist() and out["paper"] == TABLE2
    assert cli.main(["table", "3"]) == 2


def test_sigma_of_perturbation_against_spectra_module():
    """Our placement's perturbation sigma against the perturbation module's own integral."""
    from trackvib.spectra import sigma_bar
    for v in (25.0, 100.0):
        *_, sz, su, _, _ = placement(TRACK, v, FIELD, 8)
        rz, ru = sigma_bar(TRACK, v, FIELD.xc)
        assert sz == pytest.approx(float(rz), rel=1e-4)
        assert su == pytest.approx(float(ru), rel=1e-4)


@pytest.mark.parametrize("v", [25.0, 100.0])
@pytest.mark.parametrize("kappa", [0.02, 0.2, 2.5])
def test_fine_mesh_first_order_within_0_01_percent(v, kappa):
    """Issue 5: periodic solution vs the perturbation method as A -> 0 within 0.01 % with
    mesh="fine" (a quarter of the accurate element length)."""
    track = tv.preset("verification")
    fine = single_harmonic(track, v, kappa, 1e-4, mesh="fine")
    for key in ("z", "u"):
        err = abs(fine[f"rms_{key}"] / fine[f"rms_{key}_first_order"] - 1)
        assert err <= 1e-4, (v, kappa, key, err)



def test_placement_follows_the_spectrum():
    """The n nodes sit near the Gauss nodes of the distribution function of the first-order
    variance of u, computed here by quadrature."""
    v, n = 50.0, 4
    kn, _, _, sz, su, _, _ = placement(TRACK, v, FIELD, n)
    assert np.all(np.diff(kn) > 0) and kn.size == n
    dens = lambda k: spectrum_kk(k, FIELD) * abs(frf(TRACK, v, k * v)[1]) ** 2
    total = quad(dens, 0, np.inf, limit=400, epsabs=0, epsrel=1e-10)[0]
    assert su == pytest.approx(math.sqrt(2 * total) / FIELD.sigma_k, rel=1e-4)
    q = [quad(dens, 0, k, limit=400, epsabs=0, epsrel=1e-10)[0] / total for k in kn]
    x, _ = np.polynomial.legendre.leggauss(n)
    # placed by the mean density of z and u, so the u-distribution at the nodes is close to,
    # but not exactly at, the Gauss nodes; monotone and inside (0, 1)
    assert np.all(np.diff(q) > 0) and 0 < q[0] and q[-1] < 1
    assert np.max(np.abs(np.array(q) - 0.5 * (x + 1))) < 0.1
