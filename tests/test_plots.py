"""The figure helpers draw what their captions promise (smoke tests: each < 1 s)."""
import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from trackvib.plots.model import model_sketch  # noqa: E402


def test_model_sketch_labels_every_part():
    fig = model_sketch()
    texts = " ".join(t.get_text() for t in fig.axes[0].texts)
    for part in ("$m_0$", "$k_0$", "$c_0$", "$EI$", "$G$", "$D$", "\\gamma", "k(x)", "$v$", "\\tilde x = x - vt",
                 "$z(t)$", "u(\\tilde x, t)"):
        assert part in texts, part
    plt.close(fig)


def test_model_sketch_spring_widths_follow_the_stiffness():
    k = np.linspace(0.5, 1.5, 12)
    fig = model_sketch(stiffness=k)
    widths = [line.get_linewidth() for line in fig.axes[0].lines if line.get_color() == "C0"]
    assert len(widths) == k.size and np.all(np.diff(widths) > 0)
    plt.close(fig)
