"""Run a script under two PYTHONHASHSEEDs: sets of strings iterate in another order under
another seed, and a deterministic search must not follow them."""

from __future__ import annotations

import os
import subprocess
import sys

from tests.helpers.paths import ROOT


def outputs_under_hash_seeds(script: str, seeds: tuple[str, ...] = ("1", "2")) -> set[str]:
    """The distinct standard outputs of ``script`` (run from the checkout's root, which is
    on its path) under each seed: one element when nothing depends on the seed."""
    return {subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                           check=True, cwd=ROOT,
                           env={**os.environ, "PYTHONHASHSEED": seed,
                                "PYTHONPATH": str(ROOT)}).stdout
            for seed in seeds}
