"""Run one benchmark measurement in a subprocess with a time limit.

The benchmark scripts call themselves with ``--worker …``; the worker prints JSON lines, the last
one its result (an anytime planner prints one per better plan, so a kill at the limit keeps the
best so far). A subprocess is the only reliable way to stop a planner at the limit.
``pythonpath`` runs the worker against another checkout's ``gstl`` (a baseline measured in the
same run).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys


def run_worker(script: str, args: list[str], limit: float,
               pythonpath: str | None = None) -> dict:
    """``{"status": "error", ...}`` or the worker's last JSON line; killed at the limit, the
    last line it printed before (an anytime planner's best plan so far), else
    ``{"status": "timeout"}``."""
    cmd = [sys.executable, script, "--worker", *args]
    env = None
    if pythonpath is not None:
        env = {**os.environ, "PYTHONPATH": pythonpath}
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=limit, env=env)
    except subprocess.TimeoutExpired as killed:
        out = killed.stdout or ""
        if isinstance(out, bytes):  # TimeoutExpired keeps bytes even with text=True
            out = out.decode(errors="replace")
        for line in reversed(out.splitlines()):
            if line.startswith("{"):
                try:
                    return json.loads(line)
                except json.JSONDecodeError:  # cut off mid-line by the kill
                    continue
        return {"status": "timeout"}
    lines = [line for line in proc.stdout.splitlines() if line.startswith("{")]
    if proc.returncode != 0 or not lines:
        tail = (proc.stderr.strip().splitlines() or ["?"])[-1]
        return {"status": "error", "error": tail[:120]}
    return json.loads(lines[-1])
