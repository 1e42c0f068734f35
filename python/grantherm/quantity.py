# SPDX-License-Identifier: MIT
"""A measured number with its standard error and unit, as every /results dataset stores it."""

import math
from typing import NamedTuple


class Quantity(NamedTuple):
    """value ± error [unit]. ``error`` is NaN for a count (``error_blocks``, ``T_K_blocks``) or a
    number without an error dataset; ``description`` is the dataset's own text."""

    value: float
    error: float
    unit: str
    description: str = ""

    @property
    def relative_error(self):
        """error / |value| (NaN where either is not finite or the value is 0)."""
        if not (math.isfinite(self.value) and math.isfinite(self.error)) or self.value == 0.0:
            return math.nan
        return self.error / abs(self.value)

    def __str__(self):
        return f"{self.value:.6g} ± {self.error:.2g} {self.unit}"
