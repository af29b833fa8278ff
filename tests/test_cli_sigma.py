"""``python -m trackvib sigma``: output against the library, flags, bad input."""
import json
import subprocess
import sys

import pytest
from numpy.testing import assert_allclose

from trackvib import preset
from trackvib.cli import main
from trackvib.spectra import sigma_bar


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_sigma_json_matches_library(capsys):
    out = _json(capsys, ["sigma", "--preset", "fig9", "--EI", "1e5", "--v", "20", "60",
                         "--xc", "2", "--json"])
    t = preset("fig9").replace(EI=1e5)
    sz, su = sigma_bar(t, [20.0, 60.0], 2.0)
    assert_allclose(out["sigma_z_bar"], sz, rtol=1e-12)
    assert_allclose(out["sigma_u_bar"], su, rtol=1e-12)
    assert out["supercritical"] == [False, True]          # v_cr = 54.77 m/s
    assert "note" in out and out["units"] == "m^3/N"
    assert_allclose(out["vcr"], t.vcr, rtol=1e-12)


def test_sigma_text_output(capsys):
    assert main(["sigma", "--v", "25", "--xc", "5"]) == 0
    text = capsys.readouterr().out
    assert "sigma_z_bar" in text and "v_cr" in text


def test_sigma_pointloads_close_to_exact(capsys):
    a = _json(capsys, ["sigma", "--v", "30", "--xc", "5", "--json"])
    b = _json(capsys, ["sigma", "--v", "30", "--xc", "5", "--method", "pointloads", "--json"])
    assert_allclose(b["sigma_z_bar"], a["sigma_z_bar"], rtol=5e-3)
    assert b["method"] == "pointloads"


@pytest.mark.parametrize("argv,word", [
    # the validators of trackvib.params (the CLI does not re-check): they name the parameter
    (["sigma", "--v", "0", "--xc", "5"], "v must be > 0"),
    (["sigma", "--v", "10", "-3", "--xc", "5"], "got -3.0"),
    (["sigma", "--v", "10", "--xc", "0"], "xc must be > 0"),
    (["sigma", "--v", "10", "--xc", "nan"], "xc"),
    (["sigma", "--v", "10"], "--xc"),
    (["sigma", "--v", "10", "--xc", "5", "--EI", "-1"], "EI"),
    (["sigma", "--v", "10", "--xc", "5", "--method", "fem"], "method"),
])
def test_sigma_bad_input_exit_2(capsys, argv, word):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert word in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_sigma_as_subprocess():
    r = subprocess.run([sys.executable, "-m", "trackvib", "sigma", "--v", "-1", "--xc", "5"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
