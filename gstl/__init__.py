"""gstl: graph-based spatial temporal logic for robots that learn from demonstration videos.

The public surface (see :mod:`gstl.api`): :func:`parse` (GSTL text → formula),
:func:`preprocess` (RGB-D video → frame table), :func:`mine` (frame tables → domain theory),
:func:`load` (fact files → theory and problem), :class:`Planner` (proposer ⇄ verifier) and
:class:`Monitor` over a :func:`spatial_signal`, and :class:`Watcher` (a plan's execution followed
frame by frame). They load lazily, so ``import gstl`` stays cheap.
"""

from gstl.errors import GstlError, NoPlan
from gstl.logic import parse

__version__ = "0.1.0"
_API = ("preprocess", "mine", "load", "Planner", "Monitor", "spatial_signal", "Watcher")
__all__ = ["GstlError", "NoPlan", "parse", *_API, "__version__"]


def __getattr__(name: str):
    if name in _API:
        from gstl import api

        return getattr(api, name)
    raise AttributeError(f"module 'gstl' has no attribute {name!r}")
