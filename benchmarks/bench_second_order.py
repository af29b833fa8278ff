"""Benchmark: the second-order coefficients c2 (z, u) at one speed, and the validity map.

Prints c2 for the vehicle and the beam at ``--v`` (verification track, x_c = 5 m) with the
default rules, the best time of ``--repeat`` runs, the change when every rule is doubled
(panels of both variables and nodes per panel: the accuracy), and the wall time of the
whole validity map (6 tracks x 19 speeds, not written to disk).  The coefficients are
cached (``trackvib.memo``): the timed runs call the uncached function, and the map runs
against an empty cache in a temporary directory, so that nothing is read from an earlier run.

    python benchmarks/bench_second_order.py [--v 50] [--repeat 5] [--no-map]
"""
from __future__ import annotations

import argparse
import os
import tempfile
import time

from trackvib import preset
from trackvib.second_order import DEFAULT_N
from trackvib.second_order import coefficients as cached_coefficients
from trackvib.validity import validity_map

coefficients = cached_coefficients.__wrapped__          # computed every time


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--v", type=float, default=50.0)
    ap.add_argument("--xc", type=float, default=5.0)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--no-map", action="store_true")
    a = ap.parse_args()
    tr = preset("verification")
    coefficients(tr, a.v, a.xc)                                  # warm-up (imports)
    times, cpu = [], []
    for _ in range(a.repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        r = coefficients(tr, a.v, a.xc)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    (p1, m1), (p2, m2) = DEFAULT_N
    fine = coefficients(tr, a.v, a.xc, ((2 * p1, 2 * m1), (2 * p2, 2 * m2)))
    print(f"v = {a.v:g} m/s, x_c = {a.xc:g} m, rules {DEFAULT_N} (panels, nodes per panel)")
    for name in ("c2_z", "c2_u", "c2_z_psam", "c2_u_psam", "mean_shift_u"):
        x, y = getattr(r, name), getattr(fine, name)
        print(f"  {name:<13} {x:>12.7f}   doubled rules {y:>12.7f}   rel. change {abs(x / y - 1):.1e}")
    print(f"  time: best {min(times):.3f} s of {a.repeat} (median {sorted(times)[len(times) // 2]:.3f} s); "
          f"CPU time best {min(cpu):.3f} s")
    if not a.no_map:
        before = os.environ.get("TRACKVIB_CACHE")
        with tempfile.TemporaryDirectory(prefix="trackvib-bench-") as empty:
            os.environ["TRACKVIB_CACHE"] = empty
            try:
                t0 = time.perf_counter()
                m = validity_map()
                elapsed = time.perf_counter() - t0
            finally:                                 # the caller's cache again
                if before is None:
                    os.environ.pop("TRACKVIB_CACHE")
                else:
                    os.environ["TRACKVIB_CACHE"] = before
        n = len(m["labels"]) * len(m["ratios"])
        print(f"validity map: {n} coefficients in {elapsed:.1f} s")


if __name__ == "__main__":
    main()
