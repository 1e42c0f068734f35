# SPDX-License-Identifier: MIT
"""One result file of shear_md, edwards_anneal or flow_curves: its provenance, configuration,
/results, observables, curves and (on demand) trajectory, as numpy arrays and plain dicts."""

import math

import numpy as np

from . import hdf5
from .errors import FormatError
from .quantity import Quantity


class Run:
    """A complete result file of shear_md, edwards_anneal or flow_curves. ``results`` maps a
    /results name ("pressure", "all/T_eff", "paths/<path>/E_final") to a Quantity;
    ``observables`` maps a name ("shear_stress") to a Series; ``curves`` maps a species ("all",
    "large", "small") to {name: array} with ``curve_units``.

    >>> run = Run("run.h5")                                    # doctest: +SKIP
    >>> run.results["all/T_eff"]                               # doctest: +SKIP
    Quantity(value=7.2e-06, error=2e-06, unit='J', description='...')

    ``fits`` holds flow_curves' /fits the same way ("herschel_bulkley/sigma_0").
    """

    def __init__(self, path, program=None):
        self.path = str(path)
        with hdf5.open_checked(path, program) as f:
            a = f.attrs
            self.program = hdf5.text(a["program"])
            self.version = hdf5.text(a["code_version"]) if "code_version" in a else ""
            self.seed = int(a["seed"]) if "seed" in a else None
            self.schema_version = int(a["schema_version"]) if "schema_version" in a else None
            self.created_utc = hdf5.text(a["created_utc"]) if "created_utc" in a else ""
            self.configuration = hdf5.configuration(f)
            self.configuration_units = hdf5.configuration_units(f)
            if "/results" not in f and "/fits" not in f:
                raise FormatError(self.path, "has neither /results nor /fits: not a finished run")
            self.results = hdf5.quantities(f["/results"]) if "/results" in f else {}
            self.fits = hdf5.quantities(f["/fits"]) if "/fits" in f else {}
            self.observables = {}
            if "/observables" in f:
                for name, g in f["/observables"].items():
                    if "value" in g:
                        self.observables[name] = hdf5.series(f, g.name)
            self.curves, self.curve_units = {}, {}
            if "/curves" in f:
                for species, g in f["/curves"].items():
                    self.curves[species] = {n: d[...] for n, d in g.items()}
                    self.curve_units[species] = {n: hdf5.unit_of(d) for n, d in g.items()}

    def result(self, name):
        """One /results quantity; a FormatError naming the file where it is absent."""
        if name not in self.results:
            raise FormatError(self.path, f"has no /results/{name} (it holds {len(self.results)} results; see .results)")
        return self.results[name]

    def quantity(self, dataset):
        """A scalar by its full path, "/results/all/T_eff", "/fits/T_K/exponent" or a numeric key
        of the configuration, "/parameters/particles.large-radius" (as runs.tsv and table.tsv
        name them)."""
        for prefix, table in (("/results/", self.results), ("/fits/", self.fits)):
            if dataset.startswith(prefix) and dataset[len(prefix):] in table:
                return table[dataset[len(prefix):]]
        key = dataset[len("/parameters/"):] if dataset.startswith("/parameters/") else None
        if key in self.configuration:
            try:
                return Quantity(float(self.configuration[key]), math.nan, self.configuration_units.get(key, ""), "configuration")
            except ValueError:
                raise FormatError(self.path, f"configuration key {key} = {self.configuration[key]!r} is not a number") from None
        raise FormatError(self.path, f"has no scalar {dataset}")

    def trajectory(self):
        """The saved frames: step, time [s], position, image, velocity (lab frame),
        peculiar_velocity [m, m/s], box_edges (rows a, b, c with the Lees–Edwards tilt) [m], and
        the time-independent radius [m], mass [kg], species and species_names."""
        with hdf5.open_checked(self.path) as f:
            p = hdf5.require(f, "/particles/all")
            out = {"step": p["position/step"][...], "time": p["position/time"][...]}
            for name in ("position", "image", "velocity", "peculiar_velocity", "angular_velocity"):
                if name in p:
                    out[name] = p[name + "/value"][...]
            out["box_edges"] = hdf5.require(f, "/particles/all/box/edges/value")[...]
            for name in ("radius", "mass", "species", "id"):
                out[name] = hdf5.require(f, "/particles/all/" + name)[...]
            names = p["species"].attrs.get("names")
            out["species_names"] = [hdf5.text(n) for n in names] if names is not None else []
            return out


def load_shear(path):
    """A shear_md result file (FormatError if it is anything else)."""
    return Run(path, "shear_md")


def load_anneal(path):
    """An edwards_anneal result file (FormatError if it is anything else)."""
    return Run(path, "edwards_anneal")


def error_vs_time(run):
    """The run's error against run length (/results/error_vs_time) as {name: array}: the
    prefixes' fraction, time [s], strain and wall_time [s] with each quantity and its _err."""
    with hdf5.open_checked(run.path) as f:
        g = hdf5.require(f, "/results/error_vs_time")
        return {name: np.asarray(d[...]) for name, d in g.items()}
