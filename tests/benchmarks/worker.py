"""Run one benchmark measurement in a subprocess with a time limit.

The benchmark scripts call themselves with ``--worker …``; the worker prints one JSON line. A
subprocess is the only reliable way to stop a planner at the limit. ``pythonpath`` runs the
worker against another checkout's ``gstl`` (a baseline measured in the same run).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys


def run_worker(script: str, args: list[str], limit: float,
               pythonpath: str | None = None) -> dict:
    """``{"status": "timeout"}``, ``{"status": "error", ...}`` or the worker's JSON line."""
    cmd = [sys.executable, script, "--worker", *args]
    env = None
    if pythonpath is not None:
        env = {**os.environ, "PYTHONPATH": pythonpath}
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=limit, env=env)
    except subprocess.TimeoutExpired:
        return {"status": "timeout"}
    lines = [line for line in proc.stdout.splitlines() if line.startswith("{")]
    if proc.returncode != 0 or not lines:
        tail = (proc.stderr.strip().splitlines() or ["?"])[-1]
        return {"status": "error", "error": tail[:120]}
    return json.loads(lines[-1])
