#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The flow curves σ_xy(γ̇) of a study from its runs.tsv alone, as the report's
sigma_xy_<friction>.png draws them: the unperturbed run (F0) of every (φ, rate), its block-mean
shear stress with its standard error, against its shear rate, on log axes, one line per φ.

    PYTHONPATH=python python3 docs/examples/flow_curve.py docs/claims/runs.tsv frictionless flow.png

Prints the points it draws (φ, r, γ̇ [1/s], σ_xy [Pa], error [Pa]). Needs python3-matplotlib
for the figure; with OUT.png omitted it only prints.
"""
import re
import sys
from collections import defaultdict

import grantherm

# shear/<friction>/phi<phi>/r<rate>/F0_s<seed>.h5: the grid's unperturbed runs
UNPERTURBED = re.compile(r"^shear/(?P<friction>[a-z]+)/phi(?P<phi>[0-9.]+)/r(?P<rate>[^/]+)/F0_s(?P<seed>\w+)\.h5$")


def flow_curves(runs, friction):
    """{φ: [(r, γ̇, σ_xy Quantity)] sorted by γ̇} for one friction."""
    curves = defaultdict(list)
    for (path, dataset), q in runs.items():
        m = UNPERTURBED.match(path)
        if m and m["friction"] == friction and dataset == "/results/sigma_xy":
            rate = runs[(path, "/results/shear_rate")]
            curves[m["phi"]].append((m["rate"], rate.value, q))
    return {phi: sorted(points, key=lambda p: p[1]) for phi, points in sorted(curves.items())}


def main(tsv, friction, out=None):
    curves = flow_curves(grantherm.read_runs(tsv), friction)
    if not curves:
        raise SystemExit(f"{tsv}: no unperturbed {friction} run")
    for phi, points in curves.items():
        for r, rate, s in points:
            print(f"{phi}\t{r}\t{rate:.10g}\t{s.value:.10g}\t{s.error:.10g}")
    if out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for phi, points in curves.items():
            ax.errorbar([p[1] for p in points], [p[2].value for p in points], yerr=[p[2].error for p in points],
                        marker="o", capsize=3, label=f"φ = {phi}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("shear rate γ̇ [1/s]")
        ax.set_ylabel("shear stress σ_xy [Pa]")
        ax.set_title(f"flow curves, {friction}")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
