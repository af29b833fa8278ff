import sys; sys.path.insert(0, "tools/nbsrc"); from nbmk import build
build("book/report.ipynb", [
("md", r"""
(chap-report)=
# Reproduction report

In the manner of a ReScience replication {cite}`rescience2017`, this chapter lists what the paper
{cite}`andersen2003` states or shows, what this book obtains, whether they agree, and why not when they
do not. Every number in the tables below is computed when this chapter runs, by the same functions the
other chapters use (`trackvib.report` assembles the rows; the expensive results come from the shared
cache of `trackvib.results`, so they are the very numbers printed in the chapters the rows link to).

Verdicts: **agree** within the paper's printed precision (critical velocities) or within
1 %-point (relative errors of Tables 1–2); **partly** within 3 %-points, or a statement that holds
under one reading of the paper only; **disagree** otherwise.
"""),
("code", r"""
import numpy as np
from IPython.display import Markdown, display
import trackvib as tv
from trackvib import paper, report
from trackvib.results import table_grid, montecarlo_verification
from trackvib.study import figure_data, statement_checks

track, field = tv.preset("verification"), tv.preset_field("verification")
print(f"verification preset: EI = {track.EI:g} N m^2, kbar = {track.kbar:g} N/m^2, G = {track.G:g} N, "
      f"x_c = {field.xc:g} m, v_cr = {track.vcr:.2f} m/s")
"""),
("md", r"""
## Critical velocities

All seven stated critical velocities are reproduced by Eq. (15) — for the verification example only
after correcting Eq. (48) (see the errata below and {doc}`quasistatic`).
"""),
("code", r"""
rows_vcr = report.vcr_rows()
display(Markdown(report.markdown(rows_vcr)))
"""),
("code", r"""
# NBVAL_IGNORE_OUTPUT
# Tables 1-2 by the P-SAM: 25 cells x 30 FE solutions, cached (shared with the verification chapter)
ez, eu, res = table_grid(track, field, n=10)
"""),
("md", r"""
## Tables 1 and 2

Relative error (%) of $\sigma_z$ (Table 1) and $\sigma_u$ (Table 2), FE (P-SAM) against the first-order
perturbation method, for the adopted parameters and the single-harmonic amplitude $A = V$ (see
{doc}`which_parameters`). The worst difference in each row is taken over $V \ge 0.1$; the
$V = 0.01$ column has rows of its own.
"""),
("code", r"""
rows_tab = report.table_rows(ez, eu)
display(Markdown(report.markdown(rows_tab)))
"""),
("md", r"""
## The paper's statements about Tables 1–2 and its conclusions (Sections 3.1 and 4)
"""),
("code", r"""
rows_claims = report.claim_rows(ez, eu)
display(Markdown(report.markdown(rows_claims)))
"""),
("md", r"""
## Figures 3–8

The response spectra of Figs. 3–7 are regenerated in {doc}`verification`, the time histories of Fig. 8
in {doc}`psam`. The paper's figures are not available, only its descriptions of them, so the rows check
those descriptions.
"""),
("code", r"""
rows_fig = (report.spectrum_rows(track, res) + report.quasistatic_rows(track)
            + report.fem_form_rows(track) + report.fig8_rows(track))
display(Markdown(report.markdown(rows_fig)))
"""),
("md", r"""
## Figures 9 and 10

The parameter study is regenerated in {doc}`parameter_study` for $EI = 10^5, 10^7, 10^9$ N m²,
$x_c = 0.5, 5, 50$ m, the text's shear stiffnesses, and both readings of Eq. (30).
"""),
("code", r"""
v = np.linspace(1.5, 150.0, 299)
figures = {rd: {name: figure_data(name, (1e5, 1e7, 1e9), (0.5, 5.0, 50.0), v, spectrum=rd)
                for name in ("fig9", "fig10")} for rd in ("consistent", "as-printed")}
checks = {rd: statement_checks(v, figures[rd]) for rd in figures}
rows_stat = report.statement_rows(checks)
display(Markdown(report.markdown(rows_stat)))
"""),
("md", r"""
## Beyond the paper: is the P-SAM sum the total standard deviation?

The paper argues that the spectrum-weighted P-SAM rms values "still provide an estimate of the total
standard deviation", the one quantity a Monte Carlo simulation would give. {doc}`montecarlo` runs that
simulation for the full parametric model:
"""),
("code", r"""
# NBVAL_IGNORE_OUTPUT
# the Monte Carlo runs of the Monte Carlo chapter (cached) and the P-SAM for the same V
from trackvib.psam import sigma as psam_sigma
from trackvib.spectra import sigma_bar
runs = {V: montecarlo_verification(V) for V in (0.1, 0.3)}
ps = {V: psam_sigma(track, 50.0, field, V, convention="variance").err_z for V in runs}
sz_p = float(sigma_bar(track, 50.0, field.xc)[0])
"""),
("code", r"""
rows_mc = report.montecarlo_rows(runs, ps, sz_p)
display(Markdown(report.markdown(rows_mc)))
"""),
("md", r"""
## Errata and ambiguities of the printed paper

1. **Eq. (48), the verification parameters** (open question 1). As printed ($EI = \bar k = 10^7$) they give
   $v_{cr} = 158.11$ m/s, not the stated 106.42 m/s. One stiffness must be ten times smaller. Both
   candidates reproduce the critical velocity; against Tables 1–2 $\bar k = 10^6$ N/m² fits clearly better
   than $EI = 10^6$ N m² (rms difference 0.52 against 0.91 %-points for $v \le 75$ m/s), and the caption of
   Fig. 10 prints exactly this parameter set. Evidence: {doc}`quasistatic`, {doc}`which_parameters`.
2. **The single-harmonic amplitude** (open question 2). The tables are reproduced with a harmonic of
   amplitude $V\bar k$ (variance $\sigma_k^2/2$), not $\sqrt2\,V\bar k$ (variance $\sigma_k^2$): the latter
   doubles every second-order error. Evidence: {doc}`which_parameters`.
3. **Eq. (30), the moving-frame spectrum** (open question 3), is printed without the Jacobian $1/v$ of
   $\omega = \kappa v$, so it integrates to $v\sigma_k^2$. Simulated responses to sampled fields confirm
   the consistent form. The paper's statement that the response "grows significantly with the velocity"
   holds only with the printed form, so its Figs. 9–10 were most likely computed with it. Evidence:
   {doc}`spectra`, {doc}`parameter_study`.
4. **Eq. (34)** prints a leading factor; for a two-sided spectrum $\sigma_u^2 = \int\tilde S_{UU}\,d\omega$
   with factor 1 (the imaginary part is odd in $\omega$). Evidence: {doc}`spectra`.
5. **Captions of Figs. 9–10** print $G = 5\times10^7$ and $5\times10^6$ N m/m; the text's $10^6$ and $10^5$ are
   the values that reproduce all six stated critical velocities. Evidence: {doc}`parameter_study`.
6. **Fig. 8** normalises by "max(v(t))" and writes "v = 0.01" for the variation coefficient $V$; read as
   the maximum response for $V = 0.01$. Evidence: {doc}`psam`.
7. **The transparent boundaries** of the reference {cite}`andersen2001` are not given; they are derived here
   from the exact dynamic stiffness of the semi-infinite beam. Evidence: {doc}`fem_model`.
8. Minor: $g$ is not stated (9.81 m/s² is used; it scales all displacements alike and cancels in the
   relative errors); "Ornstein–Uhlenbech" for Ornstein–Uhlenbeck; the convected time in Eq. (28) is printed
   $k(\tilde x + vy)$ for $k(\tilde x + vt)$; the vehicle speed at 100 m/s in Fig. 6 is not "just below" a
   critical velocity of 158 m/s, which is a further hint that Eq. (48) is misprinted.
"""),
("md", r"""
## Summary
"""),
("code", r"""
all_rows = rows_vcr + rows_tab + rows_claims + rows_fig + rows_stat + rows_mc
count = {k: sum(r["verdict"] == k for r in all_rows) for k in ("agree", "partly", "disagree")}
print(f"{len(all_rows)} rows: {count['agree']} agree, {count['partly']} partly, {count['disagree']} disagree")
for r in all_rows:
    if r["verdict"] != "agree":
        print(f"  {r['verdict']:<9} {r['item']}")
"""),
("md", r"""
**Reproduced:** the model and its moving-frame derivation, every critical velocity (after correcting
Eq. 48), the perturbation method (exactly, not only with the paper's point-load discretisation), the
qualitative content of Figs. 3–10, and Tables 1–2 for $v \le 75$ m/s to within about half a
percentage point, with a first-order FE error two orders of magnitude below the paper's.

**Not reproduced:** the 100 m/s rows of Tables 1–2, where the paper's second-order errors are twice
ours under every reading we could test; the $V = 0.01$ column, which in the paper carries its
discretisation error; and the growth of the responses with speed in Figs. 9–10, which appears only
with Eq. (30) as printed. **Beyond the paper:** Monte Carlo simulation of the same model shows that the
P-SAM underestimates the second-order excess of the total standard deviation, because it never lets two
different harmonics interact.
"""),
])
