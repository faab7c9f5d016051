"""Exceptions of :mod:`airship_sim`.

Bad input and misuse are exceptions from this module, with messages that name
the file, the key path and what was expected. Expected numerical endings of a
simulation (touchdown, time limit) are outcome values, never exceptions.
"""

from __future__ import annotations

__all__ = ["AirshipSimError", "ConfigError"]


class AirshipSimError(Exception):
    """Base class of the errors of :mod:`airship_sim`."""


class ConfigError(AirshipSimError, ValueError):
    """A YAML configuration is malformed: missing or unknown key, wrong unit, bad value.

    ``file`` is the path of the YAML file (or a label such as ``<dict>``),
    ``key`` the dotted key path (``hull.length``) and ``expected`` what the
    loader wanted; the message joins the three.
    """

    def __init__(self, file: str, key: str, expected: str) -> None:
        self.file = file
        self.key = key
        self.expected = expected
        super().__init__(f"{file}: {key or '<top level>'}: {expected}")

    def __reduce__(self) -> tuple[type[ConfigError], tuple[str, str, str]]:
        # rebuilt from its three parts, so that it crosses a process pool intact (the
        # default pickling passes the joined message alone, and unpickling then fails)
        return (type(self), (self.file, self.key, self.expected))
