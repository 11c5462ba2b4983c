"""GSTL formulas: the AST (:mod:`gstl.logic.ast`) and the text syntax (:mod:`gstl.logic.syntax`)."""

from gstl.logic.ast import *  # noqa: F403
from gstl.logic.ast import __all__ as _ast_all


def parse(text: str, *, source: str | None = None):  # noqa: ANN201 - re-exported lazily
    """Parse GSTL text into a formula; errors name line, column and what was expected."""
    from gstl.logic.syntax import parse as _parse

    return _parse(text, source=source)


__all__ = [*_ast_all, "parse"]
