"""The suite's own rules: shared code lives in tests/helpers, and the slow tests are marked."""

from __future__ import annotations

import ast
import os
import subprocess
import sys

from tests.helpers.paths import ROOT

TESTS = ROOT / "tests"


def _imported_modules(path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
            found.update(f"{node.module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
    return found


def test_no_test_module_imports_another():
    offenders = {}
    for path in sorted(TESTS.glob("test_*.py")):
        bad = {m for m in _imported_modules(path)
               if m.startswith(("tests.test_", "tests.conftest"))
               or m in ("tests.conftest", "conftest")}
        if bad:
            offenders[path.name] = sorted(bad)
    assert not offenders


def test_slow_marks_the_pixel_to_plan_and_dask_tests():
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                           "--collect-only", "-m", "slow", "tests"], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    selected = {line.split("::")[0] for line in done.stdout.splitlines() if "::" in line}
    assert {"tests/test_demo.py", "tests/test_scale_out.py"} <= selected
    assert any("test_local_dask_cluster_matches_serial" in line
               for line in done.stdout.splitlines())
    assert "tests/test_cli_conventions.py" not in selected
