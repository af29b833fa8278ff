"""The reproduction report's row builders (trackvib.report)."""
import numpy as np

import trackvib as tv
from trackvib import paper, report


def test_verdict_thresholds():
    assert report.verdict_pp([0.2, -0.9]) == "agree"
    assert report.verdict_pp([0.2, -2.5]) == "partly"
    assert report.verdict_pp([3.5]) == "disagree"


def test_vcr_rows_are_computed():
    rows = report.vcr_rows()
    assert len(rows) == len(paper.CRITICAL_VELOCITIES) + 1
    assert all(r["verdict"] == "agree" for r in rows[:-1])
    assert rows[-1]["verdict"] == "disagree" and "158.11" in rows[-1]["ours"]


def test_table_rows_use_the_numbers_given():
    ours = np.array(paper.TABLE1)
    rows = report.table_rows(ours, np.array(paper.TABLE2) + 5.0)
    t1 = [r for r in rows if r["item"].startswith("Table 1, v")]
    t2 = [r for r in rows if r["item"].startswith("Table 2, v")]
    assert all(r["verdict"] == "agree" for r in t1)          # identical to the paper
    assert all(r["verdict"] == "disagree" for r in t2)       # 5 %-points off everywhere


def test_claims_respond_to_the_numbers():
    ez, eu = np.array(paper.TABLE1), np.array(paper.TABLE2)
    rows = {r["item"]: r for r in report.claim_rows(ez, eu)}
    # with the paper's own numbers, its own claims hold
    assert rows["at 100 m/s the error has the opposite sign"]["verdict"] == "agree"
    assert rows["Section 4: just below v_cr the error (V = 0.3) is about 15 %"]["verdict"] == "agree"
    assert rows["at 100 m/s the error is about two times that at lower speeds"]["verdict"] == "agree"


def test_markdown_table_shape():
    md = report.markdown(report.vcr_rows())
    lines = md.strip().splitlines()
    assert lines[0].startswith("| item |") and len(lines) == 2 + len(paper.CRITICAL_VELOCITIES) + 1
    assert all(line.count("|") == 7 for line in lines)


def test_fig8_rows():
    rows = report.fig8_rows(tv.preset("verification"))
    assert [r["verdict"] for r in rows] == ["agree", "agree"]


def test_quasistatic_row():
    (row,) = report.quasistatic_rows(tv.preset("verification"))
    assert row["verdict"] == "agree" and "%" in row["ours"]


def test_fem_form_row():
    """The row measures the convergence orders: about 2 as printed, about 4 by parts."""
    (row,) = report.fem_form_rows(tv.preset("verification"))
    assert row["verdict"] == "partly"
    import re
    p, q = (float(x) for x in re.findall(r"Le\^([0-9.]+)", row["ours"]))
    assert 1.8 < p < 2.2 and q > 3.5


def test_second_order_rows_and_verdicts():
    from trackvib.second_order import coefficients
    assert report.second_order_verdict(1.0, 1.05) == "agree"
    assert report.second_order_verdict(1.0, 0.6) == "partly"
    assert report.second_order_verdict(-1.0, 0.2) == "disagree"
    assert report.second_order_verdict(-0.4, -0.02) == "disagree"
    (row,) = report.second_order_rows(speeds=(75.0,))
    r = coefficients(tv.preset("verification"), 75.0, 5.0)
    assert f"{r.c2_z:.3f}" in row["ours"] and f"{r.c2_u_psam:.3f}" in row["ours"]
    assert row["verdict"] == min((report.second_order_verdict(r.c2_z, r.c2_z_psam),
                                  report.second_order_verdict(r.c2_u, r.c2_u_psam)),
                                 key=("disagree", "partly", "agree").index)
