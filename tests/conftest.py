"""Shared fixtures: paths of the repository's shipped folders."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def root() -> Path:
    return ROOT


@pytest.fixture
def table_setting() -> Path:
    return ROOT / "asp" / "table_setting"
