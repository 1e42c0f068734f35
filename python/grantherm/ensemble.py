# SPDX-License-Identifier: MIT
"""A replica_exchange ensemble: the ladder's temperatures, its per-rung series and results."""

import math

import h5py
import numpy as np

from . import hdf5
from .quantity import Quantity


class Ensemble:
    """``temperature`` [J] per rung; ``ladder`` maps a series name ("E", "E_J", "inherent/E_inherent")
    to a Series whose value is [samples, rungs]; ``results`` maps a name to a Quantity whose value
    and error are arrays over the rungs (error NaN where no _err dataset exists)."""

    def __init__(self, path):
        self.path = str(path)
        with hdf5.open_checked(path, "replica_exchange") as f:
            self.version = hdf5.text(f.attrs["code_version"]) if "code_version" in f.attrs else ""
            self.seed = int(f.attrs["seed"]) if "seed" in f.attrs else None
            self.configuration = hdf5.configuration(f)
            ladder = hdf5.require(f, "/ladder")
            self.temperature = hdf5.require(f, "/ladder/temperature")[...]
            self.ladder = {}

            def visit(name, obj):
                if isinstance(obj, h5py.Group) and "value" in obj and "step" in obj:
                    self.ladder[name] = hdf5.series(f, obj.name)

            ladder.visititems(visit)
            self.results = {}
            for name, d in hdf5.require(f, "/results").items():
                if not isinstance(d, h5py.Dataset) or name.endswith("_err"):
                    continue
                err = f["/results/" + name + "_err"][...] if name + "_err" in f["/results"] else np.full(d.shape, math.nan)
                description = hdf5.text(d.attrs["description"]) if "description" in d.attrs else ""
                self.results[name] = Quantity(np.asarray(d[...]), np.asarray(err), hdf5.unit_of(d), description)


def load_ensemble(path):
    """A replica_exchange file (FormatError if it is anything else)."""
    return Ensemble(path)
