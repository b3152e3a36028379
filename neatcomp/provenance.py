"""The software a result was computed with, recorded beside the result.

Bit-for-bit reproducibility holds for the locked environment (constraints.txt); each stored
WVF set and NEAT run folder says which versions produced it, so a result can be traced to
the lock it came from.
"""

from __future__ import annotations

import platform
from functools import cache
from importlib.metadata import PackageNotFoundError, version

# The packages whose numerics or evolution a stored result depends on.
PACKAGES = ("numpy", "scipy", "pandas", "neat-python", "gymnasium", "torch", "gplearn",
            "scikit-learn")


@cache
def versions() -> dict[str, str]:
    """{"python": "3.11.7", "numpy": "2.4.6", ...}; a package that is not installed is absent."""
    found = {"python": platform.python_version()}
    for name in PACKAGES:
        try:
            found[name] = version(name)
        except PackageNotFoundError:
            pass
    return found
