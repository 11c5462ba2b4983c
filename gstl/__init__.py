"""gstl: graph-based spatial temporal logic for robots that learn from demonstration videos.

The public surface: :func:`parse` (GSTL text → formula); the rest is reached through its modules
(``gstl.space``, ``gstl.monitor``, ``gstl.video``, ``gstl.mining``, ``gstl.planning``).
"""

from gstl.errors import GstlError, NoPlan
from gstl.logic import parse

__version__ = "0.1.0"
__all__ = ["GstlError", "NoPlan", "parse", "__version__"]
