# SPDX-License-Identifier: MIT
"""A study's small files: runs.tsv (every run's numbers, for git), table.tsv (study_report's
fitted numbers with their sources) and compare's summary.json."""

import csv
import json
import math

from .errors import FormatError
from .quantity import Quantity


def _rows(path, header):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f, delimiter="\t"))
    except OSError as e:
        raise FormatError(path, f"cannot be read ({e})") from None
    except UnicodeDecodeError:
        raise FormatError(path, f"is not a text file: expected the tab-separated header {' '.join(header)}") from None
    if not rows or rows[0][: len(header)] != header:
        raise FormatError(path, f"does not start with the header {' '.join(header)}")
    for k, row in enumerate(rows[1:], start=2):
        if len(row) < len(header):
            raise FormatError(path, f"line {k} has {len(row)} fields, not {len(header)}: truncated?")
    return rows[1:]


def _number(text):
    return math.nan if text in ("nan", "-nan", "") else float(text)


def _value(text):
    """A number, or the text itself where the entry is a word (compare's verdict)."""
    try:
        return _number(text)
    except ValueError:
        return text


def read_runs(path):
    """runs.tsv as {(file, dataset): Quantity}, file relative to the study's results directory.
    A compare report's verdict and convergence are words: their Quantity's value is that text."""
    return {(r[0], r[1]): Quantity(_value(r[2]), _number(r[3]), r[4])
            for r in _rows(path, ["file", "dataset", "value", "error", "unit"])}


def read_table(path):
    """study_report's table.tsv as a list of dicts: quantity, friction, phi, rate, species, value
    (a Quantity) and source ("file:dataset")."""
    header = ["quantity", "friction", "phi", "rate", "species", "value", "error", "unit", "source"]
    out = []
    for r in _rows(path, header):
        out.append({"quantity": r[0], "friction": r[1], "phi": r[2], "rate": r[3], "species": r[4],
                    "value": Quantity(_number(r[5]), _number(r[6]), r[7]), "source": r[8]})
    return out


def read_summary(path):
    """compare's summary.json as a dict (numbers as floats, null as None)."""
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise FormatError(path, f"cannot be read ({e})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise FormatError(path, f"is not valid JSON ({e}): truncated?") from None
