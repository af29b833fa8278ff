import sys; sys.path.insert(0, "tools/nbsrc"); from nbmk import build
build("book/intro.ipynb", [
("md", r"""
# trackvib: vibrations of a track caused by variation of the foundation stiffness

This book is an executable reproduction of

> L. Andersen and S.R.K. Nielsen, *Vibrations of a track caused by variation of the foundation
> stiffness*, Probabilistic Engineering Mechanics **18** (2003) 171–184 {cite}`andersen2003`.

A single-degree-of-freedom vehicle runs at constant speed $v$ along an infinite Bernoulli–Euler beam
on a modified Kelvin foundation (springs, a shear layer and viscous damping). The vertical spring
stiffness varies randomly along the track. Because the stiffness multiplies the displacement, the
variation is a *parametric* excitation: the vehicle and the track vibrate even though the track is
perfectly smooth and nothing pushes on them.

The paper does three things, and so does this book:

1. **The model** in a frame of reference moving with the vehicle, where the mean response is
   stationary (the paper's Eqs. 1–11 and 15; chapters {doc}`model` and {doc}`quasistatic`).
2. **A first-order perturbation method**: the parametric excitation $\hat k\,u$ is replaced by the
   additive load $-\hat k\,\bar u$, which gives frequency response functions, response spectra and
   standard deviations of the vehicle and beam displacements (Eqs. 12–34), and a parameter study
   (Figs. 9–10; chapters {doc}`field`, {doc}`perturbation`, {doc}`spectra`, {doc}`parameter_study`).
3. **A finite-element check** in the moving frame with transparent boundaries, integrated in time
   one harmonic of stiffness variation at a time (the pseudo-spectral analysis method, P-SAM;
   Figs. 3–8 and Tables 1–2; chapters {doc}`fem_model`, {doc}`psam`, {doc}`verification`,
   {doc}`which_parameters`).

Beyond the paper, the book solves the periodic stationary state exactly instead of integrating through
transients, with a consistent form of the FE convective term that converges as $L_e^4$ instead of
$L_e^2$ ({doc}`periodic`), and checks the P-SAM against a true Monte Carlo simulation of the random
track ({doc}`montecarlo`). The {doc}`report` lists every figure, table and claim with a verdict, and
{doc}`try_it_yourself` shows how to run everything with your own track.

The printed paper leaves several questions open: a parameter set that does not give the critical
velocity it states, a spectrum printed without the Jacobian of its change of variable, figure captions
that contradict the text. The book settles each with computed evidence and says where the
reproduction agrees with the paper and where it does not.
"""),
("md", r"""
## Conventions

One convention holds in every chapter and in the support package `trackvib`:

* time factor $e^{-i\omega t}$, spatial waves $e^{iK\tilde x}$;
* $\tilde x = x - vt$ is the coordinate moving with the vehicle, which travels towards $+x$;
  $\tilde x < 0$ is behind the vehicle;
* displacements $u$ (beam) and $z$ (vehicle) are positive **upward**, so the weight of the vehicle
  deflects the track to $\bar u(0) < 0$;
* SI units: m, s, kg, N; $\bar k$ in N/m², $G$ in N m/m, $EI$ in N m².

Equation numbers such as "Eq. (3)" with a link are this book's own; the paper's equations are always
called "the paper's Eq. (n)".
"""),
("md", r"""
## How the book is organised

Each chapter tells the story and calls into `trackvib`, which does all computation and is unit-tested
against independent routes (closed forms, quadratures, symmetries). The named parameter sets of the
paper are *presets*:
"""),
("code", r"""
import trackvib
from trackvib.presets import PRESETS

print(f"trackvib {trackvib.__version__}")
print(f"{'preset':<25}{'EI [N m2]':>11}{'kbar [N/m2]':>13}{'G [N]':>10}{'v_cr [m/s]':>12}  description")
for name in trackvib.preset_names():
    t = trackvib.preset(name)
    print(f"{name:<25}{t.EI:>11.0e}{t.kbar:>13.0e}{t.G:>10.0e}{t.vcr:>12.2f}  {PRESETS[name]['description']}")
"""),
("md", r"""
## How to rerun it

Everything installs from the repository's pinned `environment.txt` into a virtual environment.
From the repository root, one command builds this book with every chapter executed:

```bash
python -m venv .venv && . .venv/bin/activate && pip install -r environment.txt && jupyter-book build . --all -W -n --keep-going
```

and one command runs the whole test suite (the package tests and every chapter under `nbval`):

```bash
python -m venv .venv && . .venv/bin/activate && pip install -r environment.txt && python -m pytest
```

To use your own track, change the parameters in a chapter's first code cell (for example
`track = trackvib.preset("verification").replace(EI=5e6)`) and rerun it, or ask the command line:

```bash
python -m trackvib vcr --preset fig9 --EI 1e5
python -m trackvib quasistatic --preset verification --v 50 --x -2 0 2 --json
```
"""),
])
