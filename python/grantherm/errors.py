# SPDX-License-Identifier: MIT
"""The one exception the package raises for a file it cannot read as asked."""


class FormatError(ValueError):
    """A file of the wrong kind, truncated or missing a group: the message names the file and
    the group or attribute, so that a notebook user knows which run to redo."""

    def __init__(self, path, what):
        super().__init__(f"{path}: {what}")
        self.path = str(path)
        self.what = what
