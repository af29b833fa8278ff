import sys; sys.path.insert(0, "tools/nbsrc"); from nbmk import build
import nbformat as nbf

PATH = "book/periodic.ipynb"

# (kind, source) or (kind, source, figure) with figure = {"caption": ..., "name": ...}:
# nbmk.build takes pairs, so the figure captions are added to the cell metadata afterwards
CELLS = [
("md", r"""
(chap-periodic)=
# The exact periodic steady state

The P-SAM of {ref}`chap-psam` needs, for every wavenumber, the *stationary* response of the
finite-element model to one harmonic of the stiffness variation. The paper {cite}`andersen2003` gets
it by Newmark time integration from the quasi-static state until the transient has died out, with a
narrow-band transparent boundary {cite}`andersen2001`. A single harmonic makes the problem
time-periodic, so its stationary state can be computed directly, without time stepping, by harmonic
balance. This chapter derives that solver (`trackvib.fem.periodic.harmonic_balance`, already used by
the tables of {ref}`chap-verification`), checks it, and uses it to look at two things the paper does
not show: how the finite-element formulation of the convective term limits the accuracy, and which
harmonics the response to one stiffness harmonic contains as $V$ grows.

Conventions are those of the book: time factor $e^{-i\omega t}$, moving coordinate
$\tilde x = x - vt$, SI units.

## Derivation

### The parametric system

The FE system {eq}`eq-fem-39` in the moving frame, with the boundary term moved to the left, is

$$
M\ddot a + C\dot a + \big[\bar K + \hat K(t)\big]a = F ,
$$ (eq-per-eom)

with $F$ the vehicle's weight on its DOF. One harmonic of the stiffness variation,
$\hat k = \bar k A\cos\kappa(\tilde x + vt)$, is the sum of two complex exponentials, so

$$
\begin{gathered}
\hat K(t) = \int N^T\hat k\,N\,d\tilde x = K_-e^{-i\omega t} + K_+e^{i\omega t},\qquad
\omega = \kappa v,\\
K_\mp = \tfrac12\bar kA\,G_\mp,\qquad
G_\mp = \int N^TN\,e^{\mp i\kappa\tilde x}\,d\tilde x ,
\end{gathered}
$$ (eq-per-khat)

where the integrals run over the FE domain (outside it the support stiffness is the constant
$\bar k$). $N$ is real, so $G_+ = \overline{G_-}$ and $K_+ = \overline{K_-}$.

### Harmonic balance

$\hat K(t)$ is periodic with period $T = 2\pi/\omega$. The system is damped, so unless it is
parametrically unstable the transient dies out and the stationary response has the same period:

$$
a(t) = \sum_{h=-H}^{H} a_h\,e^{-ih\omega t}.
$$ (eq-per-ansatz)

Multiplying $e^{\mp i\omega t}$ by $e^{-ih\omega t}$ shifts the harmonic index by $\pm1$: the product
$\hat K(t)a(t)$ moves each harmonic to its two neighbours and nowhere else. Collecting the
coefficients of $e^{-ih\omega t}$ therefore gives a block-tridiagonal system,

$$
\begin{gathered}
\mathcal A(h\omega)\,a_h + K_-\,a_{h-1} + K_+\,a_{h+1} = F\,\delta_{h0},\\
h = -H,\dots,H,\qquad a_{\pm(H+1)} = 0,
\end{gathered}
$$ (eq-per-hb)

$$
\mathcal A(\omega) = \bar K + S(\omega) - i\omega C - \omega^2 M ,
$$ (eq-per-A)

the form {eq}`eq-hb` quoted in {ref}`chap-psam`. $S(\omega)$ is the exact dynamic stiffness
{eq}`eq-fem-dtn` of the semi-infinite beams beyond the two ends. Each harmonic is a single frequency
$h\omega$, so $S(h\omega)$ can be evaluated exactly for each one. The truncation of the beam is then
exact at every harmonic: nothing is reflected at the ends. A time integrator has the whole spectrum
at once and must use a real, narrow-band localisation $S(\omega)\approx K_b - i\omega C_b$, fitted
at $\omega_e = \kappa v$ ({ref}`chap-fem-model`). That boundary still reflects part of every wave of nonzero
frequency, and a long domain has to make the reflections harmless. The stiffness variation, as in the paper,
acts inside the FE domain only. The default domain ends where $\bar u$ has fallen to $10^{-6}$ of
its peak.

A single cosine couples only neighbouring harmonics. A stiffness field made of many harmonics would
couple every pair of frequencies that differ by one of its wavenumbers times $v$. The P-SAM never
solves that problem; {ref}`chap-montecarlo` does.

### The real form

$a(t)$ is real, so $a_{-h} = \overline{a_h}$, and with $\mathcal A(-\omega) = \overline{\mathcal A(\omega)}$
the equations for $-h$ are the conjugates of those for $h$. Only $a_0$ (real) and
$a_h = p_h + iq_h$, $h = 1,\dots,H$, are unknown. With $K_- = K_r + iK_i$ and
$\mathcal A(h\omega) = A_r + iA_i$, the equation for $h = 0$ reads
$\mathcal A(0)a_0 + K_-\overline{a_1} + K_+a_1 = \mathcal A(0)a_0 + 2\operatorname{Re}(K_+a_1) = F$, and those
for $h \ge 1$ split into real and imaginary parts:

$$
\begin{aligned}
&\mathcal A(0)\,a_0 + 2\big(K_r\,p_1 + K_i\,q_1\big) = F, \\
&\begin{bmatrix} A_r & -A_i\\ A_i & A_r\end{bmatrix}\!\begin{bmatrix} p_h\\ q_h\end{bmatrix}
+ \begin{bmatrix} K_r & -K_i\\ K_i & K_r\end{bmatrix}\!\begin{bmatrix} p_{h-1}\\ q_{h-1}\end{bmatrix}
+ \begin{bmatrix} K_r & K_i\\ -K_i & K_r\end{bmatrix}\!\begin{bmatrix} p_{h+1}\\ q_{h+1}\end{bmatrix} = 0,
\end{aligned}
$$ (eq-per-real)

with $p_0 = a_0$, $q_0 = 0$ in the equation for $h = 1$.

This is a real system with $(2H+1)$ unknowns per DOF, half the size of the complex system
{eq}`eq-per-hb` for $h = -H,\dots,H$.

### Deviations from the quasi-static state

The P-SAM records $z - \bar z$ and $u(0,t) - \bar u(0)$. With $\bar a$ from
$[\bar K + S(0)]\bar a = F$, the unknowns are the deviations $b_h = a_h - \bar a\,\delta_{h0}$:

$$
\mathcal A(h\omega)\,b_h + K_-\,b_{h-1} + K_+\,b_{h+1} = -K_-\bar a\,\delta_{h1} - K_+\bar a\,\delta_{h,-1}.
$$ (eq-per-dev)

In the real form only the rows of $p_1$, $q_1$ have a right-hand side, $-K_-\bar a$. This matters
for small $A$. The first harmonic is $O(A)$ and the mean deviation $b_0$ is $O(A^2)$ (it is reached in
two steps, $0 \to 1 \to 0$). Computing $a_0$ and then subtracting $\bar a$ would lose about
$|\log_{10}A^2|$ digits, all of them at $A = 10^{-8}$. Solved for directly, $b_h$ has full relative
accuracy for any $A$.

### The vehicle DOF

The vehicle row of harmonic $h$ is $d_h z_h + e_h u_h = F_z\delta_{h0}$, with

$$
d_h = k_0 - i\omega_hc_0 - \omega_h^2m_0,\qquad e_h = -(k_0 - i\omega_hc_0),\qquad \omega_h = h\omega ,
$$ (eq-per-vehicle)

and $u_h$ the beam displacement under the vehicle. For the deviations ($F_z$ does not enter
{eq}`eq-per-dev`) it gives $z_h = -e_hu_h/d_h$, and the $u(0)$ row of the beam gains $-e_h^2/d_h$ on its
diagonal. The vehicle DOF is eliminated harmonic by harmonic and recovered afterwards. Only
a harmonic at the vehicle's own resonance, $d_h \approx 0$, cannot be condensed; the solver then falls back
to the complex form.

### A banded matrix

Every beam DOF (the $u$, $\theta$ of a node) couples with the DOFs of its neighbouring nodes, at
most 3 indices away. {eq}`eq-per-real` couples the block of $(p_h, q_h)$ with those of $h \pm 1$, at most
3 blocks away ($p_h$ with $q_{h+1}$). Ordering the unknowns DOF by DOF, with the $2H+1$
harmonic unknowns of one DOF next to each other,

$$
x_{(2H+1)j + \beta},\qquad j = \text{beam DOF},\quad
\beta = 0\ (a_0),\ 2h-1\ (p_h),\ 2h\ (q_h),
$$ (eq-per-order)

makes the matrix banded with half-bandwidth $3(2H+1) + 3$. LAPACK's banded solver `dgbsv` then
costs $O\big(N(2H+1)^3\big)$ for $N$ beam DOFs, linear in the length of the mesh. Two
algebraically equivalent forms are kept for checking: `solver="complex"` (the complex system
{eq}`eq-per-hb` as written, sparse LU) and `solver="real"` ({eq}`eq-per-real` with the vehicle DOF
kept, sparse LU).

### Choosing $H$

Over one period the mean square of the deviation of DOF $i$ splits into harmonics,

$$
\overline{(a_i - \bar a_i)^2} = |b_{0,i}|^2 + \sum_{h=1}^{H} 2\,|b_{h,i}|^2 ,
$$ (eq-per-ms)

(`PeriodicResponse.mean_square_by_harmonic`). The harmonics fall off geometrically. $H$ starts
at a few harmonics (more for larger $A$). It is raised, as far as the decay of the last harmonics
predicts, until the outermost pair $h = \pm H$ carries less than $\mathrm{tol} = 10^{-8}$ of the mean
square of both $z$ and $u(0)$. Truncating there changes the rms by a fraction of $\mathrm{tol}$ (the
truncation table below shows it), far below the $10^{-6}$ the P-SAM needs. This is the
only approximation the periodic solver adds to the FE model. There is no time step and no boundary
reflection.
"""),
("code", r"""
import numpy as np
import pandas as pd
import matplotlib.pyplot as plt
from IPython.display import display
import trackvib as tv
from trackvib import paper
from trackvib.fem.newmark import rules
from trackvib.fem.periodic import harmonic_balance, SOLVERS
from trackvib.psam import (periodic_model, single_harmonic, accurate_element_length,
                           first_order_mesh_error, amplitude_for, ADOPTED_CONVENTION)
from trackvib.results import table_grid

track, field = tv.preset("verification"), tv.preset_field("verification")
print(f"preset 'verification': EI = {track.EI:g} N m^2, kbar = {track.kbar:g} N/m^2, "
      f"v_cr = {track.vcr:.2f} m/s")
"""),
("md", r"""
## Checks

### Three solvers, one answer

The banded real form, the complex form and the unbanded real form solve the same equations, so
they must agree to round-off. The check covers low and high speed, short and long stiffness
wavelengths, and small and large amplitudes:
"""),
("code", r"""
print(f"{'v':>5}{'kappa':>7}{'A':>6}{'H':>4}{'rms_z [m]':>13}{'rms_u [m]':>13}   largest relative difference from 'banded'")
for v, kap, A in ((25.0, 1.0, 0.1), (50.0, 0.2, 0.5), (93.0, 0.3, 0.4), (100.0, 0.05, 0.3)):
    model = periodic_model(track, v, kap)
    r = {s: harmonic_balance(model, kap, A, solver=s) for s in SOLVERS}
    d = {s: max(abs(r[s].rms_z / r["banded"].rms_z - 1), abs(r[s].rms_u / r["banded"].rms_u - 1))
         for s in ("complex", "real")}
    txt = "   ".join(f"{s}: " + ("< 1e-10" if d[s] < 1e-10 else f"{d[s]:.1e}") for s in d)
    print(f"{v:>5g}{kap:>7g}{A:>6g}{r['banded'].H:>4d}{r['banded'].rms_z:>13.5e}{r['banded'].rms_u:>13.5e}   {txt}")
"""),
("md", r"""
### Truncation of the harmonic series

The rms of $z - \bar z$ for a fixed number of harmonics $H$, against $H = 12$, for a large
amplitude near the critical speed. The last column is the share of the mean square carried by the
outermost harmonic (the quantity the adaptive rule tests):
"""),
("code", r"""
v, kap, A = 93.0, 0.3, 0.4
model = periodic_model(track, v, kap)
ref = harmonic_balance(model, kap, A, H=12).rms_z
print(f"v = {v:g} m/s, kappa = {kap:g} rad/m, A = {A:g}: {model.ndof} DOFs, Le = {model.mesh.Le:.3f} m")
print(f"{'H':>3}{'rms_z [m]':>18}{'rms_z / rms_z(H=12) - 1':>26}{'share of |h| = H':>19}")
for H in range(1, 13):
    r = harmonic_balance(model, kap, A, H=H)
    ms = r.mean_square_by_harmonic(model.mesh.iz)
    c, s = r.rms_z / ref - 1, ms[H] / ms.sum()
    print(f"{H:>3}{r.rms_z:>18.9e}{'< 1e-11' if abs(c) < 1e-11 else f'{c:+.2e}':>26}"
          f"{'< 1e-14' if s < 1e-14 else f'{s:.2e}':>19}")
r = harmonic_balance(model, kap, A)
print(f"adaptive rule (tol = 1e-8): H = {r.H}, rms_z = {r.rms_z:.9e} m")
"""),
("md", r"""
Each added harmonic reduces the change by two to four orders of magnitude. From $H = 4$ on
the change is below $10^{-11}$, and beyond that only round-off is left. The $H$ that the adaptive
rule chooses (last line) carries a share well below $10^{-8}$.

### The first-order limit

For a very small amplitude ($A = 10^{-6}$) the FE rms must tend to the first-order perturbation
value $|H_{ZK}(\kappa v)|\,\bar kA/\sqrt2$ (and the same for $u$) of {ref}`chap-perturbation`. Any
remaining difference is discretisation error. The check runs over the five speeds of the tables
and ten wavenumbers from 0.01 to 5 rad/m, on the P-SAM's mesh (`accurate_element_length`), for the
paper's element formulation and for the consistent one of the next section:
"""),
("code", r"""
kaps = np.geomspace(0.01, 5.0, 10)
print(f"A = 1e-6, {kaps.size} wavenumbers {kaps[0]:g} ... {kaps[-1]:g} rad/m: "
      f"worst |rms / rms_first-order - 1| over z and u [%]")
print(f"{'v':>5}{'paper':>10}{'consistent':>12}")
worst = {"paper": 0.0, "consistent": 0.0}
for v in (25.0, 50.0, 75.0, 93.0, 100.0):
    row = {}
    for f in worst:
        rs = [single_harmonic(track, v, float(k), 1e-6, form=f) for k in kaps]
        row[f] = 100 * max(max(abs(r["rms_z"] / r["rms_z_first_order"] - 1),
                               abs(r["rms_u"] / r["rms_u_first_order"] - 1)) for r in rs)
        worst[f] = max(worst[f], row[f])
    print(f"{v:>5g}{row['paper']:>10.4f}{row['consistent']:>12.4f}")
print(f"worst: paper {worst['paper']:.4f} %, consistent {worst['consistent']:.4f} % (target 0.01 %)")
"""),
("md", r"""
The relative errors of $z$ and $u(0)$ are the same for each wavenumber. For one harmonic the
vehicle is exact, $z_h = -e_hu_h/d_h$, both in the FE model and in the perturbation method, so $z$
inherits the relative error of $u(0)$. With the paper's formulation the worst case is about
0.14 %, above the 0.01 % target. With the consistent formulation it is a few thousandths of a per
cent, on the same mesh.

## The element formulation: a finding

The paper's Eq. (41), {eq}`eq-fem-40` here, contains the convective term of the damping,
$\int N^T vD\,N'''\,d\tilde x$, integrated element by element. The Hermite cubics have a continuous
slope but a curvature $u''$ that is linear in each element and jumps at the nodes. Its derivative is
therefore

$$
u''' = \big(u'''\big)_{\text{elementwise}} + \sum_n \big[u''\big]_n\,\delta(\tilde x - \tilde x_n),
$$ (eq-per-delta)

with $[u'']_n$ the jump at node $n$. The element integrals see only the first part. The Galerkin
equations then miss the point loads $\tilde N^T(\tilde x_n)\,vD\,[u'']_n$: the element is
non-conforming for this term. The jumps of an FE solution are $O(L_e^2)$, and so is the error. Integrated
by parts over the whole domain, the term needs only $u''$, which the cubics represent well:

$$
\int \tilde N^T vD\,u'''\,d\tilde x = -\int \tilde N'^T vD\,u''\,d\tilde x
+ \Big[\tilde N^T vD\,u''\Big]_{\tilde x_b^-}^{\tilde x_b^+}.
$$ (eq-per-parts)

The element by element sum of the first term includes the node jumps of {eq}`eq-per-delta`
automatically. The end term uses the exterior's curvature, $u'' = T_{1\cdot}(u,\theta)$ of
{ref}`chap-fem-model`, and becomes part of the exact dynamic stiffness $S(\omega)$ (`form="consistent"`
in `trackvib.fem.elements` and `trackvib.fem.boundary`). The first-order error of $H_{ZK}$ against the
closed form shows the difference:
"""),
("code", r"""
v, kap = 100.0, 0.2
L0, Lmax = accurate_element_length(track, v, kap), rules(track, v, kap).Le_max
Les = np.minimum(L0 * np.array([4.0, 2.0, 1.0, 0.5, 0.25]), Lmax)
err = {f: np.array([first_order_mesh_error(track, v, kap, Le, form=f, tol=1e-9) for Le in Les])
       for f in ("paper", "consistent")}
order = {f: np.log(e[:-1] / e[1:]) / np.log(Les[:-1] / Les[1:]) for f, e in err.items()}
print(f"v = {v:g} m/s, kappa = {kap:g} rad/m: accurate Le = {L0:.4f} m, largest Le of the paper's rules {Lmax:.4f} m")
print(f"{'Le [m]':>8}{'|H_ZK,FE / H_ZK - 1|':>34}{'observed order':>30}")
print(f"{'':>8}{'paper':>17}{'consistent':>17}{'paper':>15}{'consistent':>15}")
for i, Le in enumerate(Les):
    o = "" if i == 0 else f"{order['paper'][i - 1]:>15.2f}{order['consistent'][i - 1]:>15.2f}"
    print(f"{Le:>8.4f}{err['paper'][i]:>17.3e}{err['consistent'][i]:>17.3e}{o}")
""", None),
("code", r"""
fig, ax = plt.subplots(figsize=(6, 4))
for f, mk in (("paper", "o-"), ("consistent", "s-")):
    ax.loglog(Les, err[f], mk, label=f"form = '{f}'")
for p, f in ((2, "paper"), (4, "consistent")):
    ax.loglog(Les, err[f][-1] * (Les / Les[-1]) ** p, "k:", lw=1)
    ax.annotate(f"$L_e^{p}$", (Les[1], err[f][-1] * (Les[1] / Les[-1]) ** p), textcoords="offset points",
                xytext=(4, -12))
ax.axvline(L0, color="0.6", lw=0.8, ls="--")
ax.annotate("P-SAM mesh", (L0, 0.04), xycoords=("data", "axes fraction"), xytext=(3, 0),
            textcoords="offset points", color="0.4")
ax.set_xlabel(r"element length $L_e$ [m]"); ax.set_ylabel(r"$|H_{ZK}^{FE}/H_{ZK} - 1|$")
ax.set_title(f"first-order error, v = {v:g} m/s, kappa = {kap:g} rad/m"); ax.legend()
plt.show()
""", {"caption": "First-order error of the FE vehicle response against the closed form, for the "
                 "paper's element formulation (Eq. 41, element by element) and the consistent one "
                 "(the convective term integrated by parts). Dotted: slopes 2 and 4.",
      "name": "fig-per-convergence"}),
("md", r"""
{numref}`fig-per-convergence` shows second-order convergence with the paper's formulation and
fourth-order convergence with the consistent one. On the P-SAM's mesh the consistent error is more
than two orders of magnitude smaller. The largest element of the paper's own rules (the first row)
leaves about 2 % with Eq. (41) as printed at this wavenumber. That is the same order as the paper's
$V = 0.01$ column (−0.4 % to 0.9 %), which should be zero at first order. The domain
of this study ends where $\bar u < 10^{-9}$ of its peak instead of the default $10^{-6}$: the
variation cut off outside the default domain changes $H_{ZK}$ by a few $10^{-8}$, which would hide
the $L_e^4$ rate on the finest mesh. For the P-SAM that is irrelevant. The book uses the
consistent form (`trackvib.psam.DEFAULT_FORM`) for all tables.

## Which harmonics does one stiffness harmonic excite?

The paper's Fig. 8 hints that at $V = 0.5$ the response is no longer a pure harmonic: the dips
deepen more than the peaks grow (see {ref}`chap-psam`). The harmonic balance measures this
directly. By {eq}`eq-per-ms` the mean square of $z - \bar z$ splits into the mean settlement
($h = 0$), the excited harmonic ($h = 1$) and its overtones ($h \ge 2$). The amplitude follows the
adopted convention, $A = V$:
"""),
("code", r"""
kap, Vs = 0.2, (0.01, 0.1, 0.2, 0.3, 0.4, 0.5)
share, mean = {}, {}
print(f"kappa = {kap:g} rad/m, convention {ADOPTED_CONVENTION!r}: share of the mean square of z - zbar | u(0) - ubar(0)")
print(f"{'v':>5}{'V':>6}{'H':>4}{'H_min':>6}{'h = 1':>10}{'h = 0':>10}{'h >= 2':>10}  |{'h = 1':>9}{'h = 0':>10}{'h >= 2':>10}")
for v in (50.0, 100.0):
    model = periodic_model(track, v, kap)
    for V in Vs:
        r = harmonic_balance(model, kap, amplitude_for(V, ADOPTED_CONVENTION))
        sz, su = (r.mean_square_by_harmonic(i) / r.mean_square_by_harmonic(i).sum() for i in (model.mesh.iz, model.mesh.iu0))
        share[v, V], mean[v, V] = (sz, su), r.dev0[model.mesh.iz].real
        Hmin = next(h for h in range(1, r.H + 1) if max(sz[h], su[h]) < 1e-8)
        print(f"{v:>5g}{V:>6g}{r.H:>4d}{Hmin:>6d}{sz[1]:>10.5f}{sz[0]:>10.2e}{sz[2:].sum():>10.2e}  |"
              f"{su[1]:>9.5f}{su[0]:>10.2e}{su[2:].sum():>10.2e}")
print("mean of z - zbar at V = 0.5: " + ", ".join(f"{v:g} m/s {1e3 * mean[v, 0.5]:+.4f} mm" for v in (50.0, 100.0)))
"""),
("code", r"""
fig, axes = plt.subplots(2, 2, figsize=(9, 6), sharey=True)
w = 0.8 / len(Vs)
for row, v in zip(axes, (50.0, 100.0)):
    for ax, j, name in ((row[0], 0, "vehicle z"), (row[1], 1, "beam u(0)")):
        for k, V in enumerate(Vs):
            s = share[v, V][j]
            ax.bar(np.arange(s.size) - 0.4 + (k + 0.5) * w, s, w, label=f"V = {V:g}")
        ax.set_yscale("log"); ax.set_ylim(1e-14, 2)
        ax.set_title(f"{name}, v = {v:g} m/s", fontsize=10)
        ax.set_xticks(range(7))
    row[0].set_ylabel("share of mean square")
for ax in axes[1]:
    ax.set_xlabel("harmonic h (frequency h kappa v)")
axes[0, 1].legend(fontsize=7, ncol=2)
fig.tight_layout()
plt.show()
""", {"caption": "Share of the mean square of the deviation from the quasi-static state carried by each "
                 "harmonic h of the excitation frequency, for one stiffness harmonic (kappa = 0.2 rad/m, "
                 "A = V). h = 0 is the mean settlement.",
      "name": "fig-per-harmonics"}),
("md", r"""
`H` is the truncation the adaptive rule chose, `H_min` the smallest $H$ whose outermost harmonic
already carries less than $10^{-8}$ (the rule starts from a few harmonics and never lowers $H$).
{numref}`fig-per-harmonics` and the table show three things:

* **All departures from a pure harmonic are second order.** The shares of $h = 0$ and $h \ge 2$ grow
  like $V^2$: at $V = 0.01$ both are below $10^{-4}$, at $V = 0.5$ they reach several per cent, and the
  harmonics decay more slowly the larger $V$.
* **The mean settlement is the main departure.** The response is not linear in the stiffness, so
  a stiffness that varies about $\bar k$ does not leave the vehicle at $\bar z$ on average. The mean of
  $z - \bar z$ (last line of the output above) is downward at 50 m/s, which is the asymmetry of Fig. 8, but upward
  at 100 m/s, near the critical speed. At 100 m/s and $V = 0.5$ it carries a fifth of the mean
  square of $z$. The P-SAM's rms is taken about $\bar z$, so it includes this mean.
* **The overtones depend on the speed.** At 50 m/s the harmonics $h \ge 2$ carry 2 % ($z$) and 5 % ($u$)
  at $V = 0.5$. At 100 m/s they carry less than 0.2 %, and the first harmonic loses its share to the
  mean settlement instead.

## Tables 1 and 2: periodic solver and Newmark

Tables 1–2 (relative error of $\sigma_z$ and $\sigma_u$, FE against perturbation, %) are computed with
the periodic solver at the book's setting: $n = 10$ wavenumbers per cell, checked with $2n$
({ref}`chap-verification`). To compare the two solvers at equal quadrature, both are also run with
$n = 4$ wavenumbers, on the same mesh, with the same element formulation and amplitude convention.
The Newmark sweep integrates every wavenumber through its transient, period by period, until the
rms is stationary to $10^{-5}$ ({ref}`chap-psam`). It is the slow part, a minute or two on two cores,
and it is cached on disk like the others (`trackvib.sweep`).
"""),
("code", r"""
# NBVAL_IGNORE_OUTPUT
# progress bars only; all three sweeps are cached (trackvib.results), the first is shared with the verification chapter
ez10, eu10, _ = table_grid(track, field)
ez_p, eu_p, _ = table_grid(track, field, n=4, check=False, method="periodic")
ez_n, eu_n, _ = table_grid(track, field, n=4, check=False, method="newmark")
"""),
("code", r"""
def table(printed, p10, p4, n4):
    idx = pd.MultiIndex.from_product([[f"{v:g}" for v in paper.TABLE_V], [f"{V:g}" for V in paper.TABLE_VARIATION]],
                                     names=["v [m/s]", "V"])
    cols = {"paper": printed, "periodic n=10": p10, "periodic n=4": p4, "Newmark n=4": n4,
            "Newmark - periodic (n=4)": np.subtract(n4, p4), "periodic (n=10) - paper": np.subtract(p10, printed)}
    return pd.DataFrame({k: np.ravel(x) for k, x in cols.items()}, index=idx)

tab1, tab2 = table(paper.TABLE1, ez10, ez_p, ez_n), table(paper.TABLE2, eu10, eu_p, eu_n)
print("Table 1: relative error of sigma_z [%]")
with pd.option_context("display.float_format", "{:.3f}".format):
    display(tab1)
"""),
("code", r"""
print("Table 2: relative error of sigma_u(0) [%]")
with pd.option_context("display.float_format", "{:.3f}".format):
    display(tab2)
"""),
("code", r"""
for name, t in (("Table 1", tab1), ("Table 2", tab2)):
    dn = t["Newmark - periodic (n=4)"].abs()
    dq = (t["periodic n=10"] - t["periodic n=4"]).abs()
    dp = t["periodic (n=10) - paper"]
    print(f"{name}: largest |Newmark - periodic| (n = 4) {dn.max():.4f} %-points (v = {dn.idxmax()[0]} m/s, "
          f"V = {dn.idxmax()[1]}); largest |periodic n=10 - n=4| {dq.max():.3f}; "
          f"rms(periodic n=10 - paper) {np.sqrt((dp ** 2).mean()):.2f} %-points")
"""),
("md", r"""
Newmark and the periodic solver agree to better than $10^{-2}$ %-points in every cell of both
tables, a relative difference of order $10^{-4}$ in $\sigma$. That is the accuracy of the time
integration itself (its step and its stationarity test, {ref}`chap-psam`), and below the printed
precision (0.01) of the paper. In each row the difference hardly changes
with $V$. It is a first-order difference (time step and narrow-band boundary at the excited
harmonic), not one in the parametric coupling. So the Newmark P-SAM, run long enough,
converges to the periodic steady state of {eq}`eq-per-hb`. The periodic solver computes that
state directly and exactly in time and at the boundary. What remains between the book and the paper
(the last column; discussed in {ref}`chap-verification` and {ref}`chap-which-parameters`) is
therefore not a matter of time stepping, transients or boundaries. The quadrature over wavenumbers
matters more than the solver: going from $n = 4$ to $n = 10$ changes the entries by up to a few
tenths of a %-point at $V = 0.4$.

How much faster the direct solve is on the full sweep is measured by
`benchmarks/bench_tables_periodic_vs_newmark.py`, not here.

## What this changes

* **No time stepping.** The paper's method must integrate every wavenumber through its transient
  until the response is stationary, with a time step and a mesh tied together by Courant rules. The
  periodic solve is one banded linear system per wavenumber and amplitude, whose size is set by the
  mesh and a handful of harmonics.
* **No approximate boundary.** The exact dynamic stiffness is used at every harmonic, so the domain
  only has to contain the stiffness variation that matters, not absorb reflections.
* **Controlled accuracy.** The truncation in $H$ is adaptive and negligible ($\sim 10^{-9}$ in the rms).
  What remains is the FE mesh. Here the paper's element formulation was the limit: it converges
  only as $L_e^2$. Integrating the convective term by parts restores $L_e^4$ and a first-order error of
  a few $10^{-5}$ on the same mesh.
* **The P-SAM itself is unchanged.** It still applies one stiffness harmonic at a time and adds
  the mean squares. Harmonic balance makes each of those runs exact, but it cannot recover the
  interaction of *different* harmonics of a random field, which is second order as well. What the
  P-SAM misses for that reason is the subject of {ref}`chap-montecarlo`.
"""),
]

build(PATH, [c[:2] for c in CELLS])
nb = nbf.read(PATH, as_version=4)
for cell, c in zip(nb.cells, CELLS):
    if len(c) > 2 and c[2] is not None:
        cell.metadata["mystnb"] = {"figure": dict(c[2])}
nbf.write(nb, PATH)
