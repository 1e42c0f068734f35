# SPDX-License-Identifier: MIT
"""Reading our HDF5 files with h5py: every failure as a FormatError naming the file and group."""

import math

import h5py
import numpy as np

from .errors import FormatError
from .quantity import Quantity

PROGRAMS = ("shear_md", "edwards_anneal", "replica_exchange", "enumerate_stationary")


def open_checked(path, program=None):
    """The file opened read-only, after checking that it is one of ours, complete, and (if
    ``program`` is given) written by that program."""
    try:
        f = h5py.File(path, "r")
    except OSError as e:  # missing, truncated or not HDF5
        raise FormatError(path, f"cannot be opened as HDF5 ({e})") from None
    attrs = f.attrs
    if "program" not in attrs:
        f.close()
        raise FormatError(path, "has no root attribute 'program': not a grantherm output file")
    found = text(attrs["program"])
    if program is not None and found != program:
        f.close()
        raise FormatError(path, f"is a {found} file, not a {program} file")
    if "complete" in attrs and int(attrs["complete"]) != 1:
        f.close()
        raise FormatError(path, "is not complete (root attribute complete = 0): the run was cut short; resume it with --resume")
    return f


def text(value):
    """An HDF5 string attribute or dataset as str (h5py gives bytes for fixed-length strings)."""
    if isinstance(value, bytes):
        return value.decode("utf-8")
    if isinstance(value, np.ndarray) and value.shape == ():
        return text(value[()])
    return str(value)


def require(f, name):
    """The object at ``name``, or a FormatError naming the file and the group."""
    if name not in f:
        raise FormatError(f.filename, f"has no {name}")
    return f[name]


def unit_of(obj):
    return text(obj.attrs["unit"]) if "unit" in obj.attrs else ""


def scalar(f, name):
    """/results-style scalar ``name`` with ``name_err`` beside it, as a Quantity."""
    d = require(f, name)
    if d.shape != ():
        raise FormatError(f.filename, f"{name} is not a scalar (shape {d.shape})")
    error = f[name + "_err"][()] if (name + "_err") in f else math.nan
    description = text(d.attrs["description"]) if "description" in d.attrs else ""
    return Quantity(float(d[()]), float(error), unit_of(d), description)


def quantities(group):
    """Every scalar of a /results group (recursively) as {relative name: Quantity}; ``_err``
    datasets fold into their quantity, arrays are left to their own readers."""
    out = {}

    def visit(name, obj):
        if not isinstance(obj, h5py.Dataset) or obj.shape != () or name.endswith("_err"):
            return
        full = obj.name
        out[name] = scalar(obj.file, full)

    group.visititems(visit)
    return out


class Series(dict):
    """An H5MD time series: ``step``, ``time`` [s] and ``value`` arrays, with ``unit`` (of the
    value) and ``time_unit``."""

    @property
    def unit(self):
        return self["unit"]


def series(f, name):
    """The H5MD element ``name`` (a group holding step, time, value) read whole."""
    g = require(f, name)
    for part in ("step", "time", "value"):
        if part not in g:
            raise FormatError(f.filename, f"{name} has no {part}: not an H5MD time series")
    value = g["value"]
    return Series(step=g["step"][...], time=g["time"][...], value=value[...], unit=unit_of(value),
                  time_unit=unit_of(g["time"]))


def configuration(f):
    """The resolved configuration: {key: value as text} from the attributes of /parameters (one
    per key, "particles.count"), and the INI text of /parameters/configuration under "ini"; for
    flow_curves, whose only input is its files, {"inputs": [the files fitted]}."""
    if "/parameters" not in f and "/fits/inputs" in f:
        return {"inputs": [text(x) for x in f["/fits/inputs"][...]]}
    out = {key: text(v) for key, v in require(f, "/parameters").attrs.items()}
    out["ini"] = text(require(f, "/parameters/configuration")[()])
    return out


def configuration_units(f):
    """{key: unit} of the configuration's keys (/parameters/units), {} where not recorded."""
    return {key: text(v) for key, v in f["/parameters/units"].attrs.items()} if "/parameters/units" in f else {}
