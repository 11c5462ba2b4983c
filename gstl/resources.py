"""Find the shipped encodings, fact files and data, installed or in a source checkout.

A wheel carries them under ``gstl/_share``; a source checkout (or an editable install) keeps them
at the top of the repository, beside the package.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def shared_dir(name: str) -> Path:
    """``name`` is one of ``encodings``, ``asp`` or ``data``."""
    for candidate in (_PACKAGE / "_share" / name, _PACKAGE.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"gstl cannot find its {name}/ folder (looked in {_PACKAGE})")


def encodings_dir() -> Path:
    return shared_dir("encodings")


def asp_dir() -> Path:
    return shared_dir("asp")


def data_dir() -> Path:
    return shared_dir("data")
