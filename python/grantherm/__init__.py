# SPDX-License-Identifier: MIT
"""grantherm: read what the grantherm programs write, into numpy arrays and plain dicts.

    import grantherm
    run = grantherm.load_shear("results/ci/shear/frictionless/phi0.7251/r1e-3/F0.03_s1.h5")
    run.results["all/T_eff"]          # Quantity(value, error, unit, description)
    run.observables["shear_stress"]   # Series: step, time, value, unit
    run.curves["all"]["msd_z"]        # the MSD against run.curves["all"]["lag_time"]
    grantherm.read_runs("docs/claims/runs.tsv")[("shear/...h5", "/results/all/T_eff")]

Depends on numpy and h5py only (Debian: python3-numpy, python3-h5py). Layout:
docs/results-format.md; guide: docs/python.md.
"""

from .ensemble import Ensemble, load_ensemble
from .errors import FormatError
from .quantity import Quantity
from .run import Run, error_vs_time, load_anneal, load_shear
from .study import read_runs, read_summary, read_table

__all__ = ["Ensemble", "FormatError", "Quantity", "Run", "error_vs_time", "load_anneal", "load_ensemble", "load_shear",
           "read_runs", "read_summary", "read_table"]
