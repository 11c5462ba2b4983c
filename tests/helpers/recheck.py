"""Counts of the plans ``Planner.plan`` returned in this test session and how many of them were
re-checked (filled by the session fixture in conftest.py)."""

from __future__ import annotations

RECHECKED = {"returned": 0, "rechecked": 0}
