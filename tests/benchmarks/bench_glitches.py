"""How well the glitch reader (gstl.mining.glitches) finds the depth glitches of a generated corpus.

A generated take's truth file lists its glitches (``noise.glitches``: object, first and last
frame, 1-based). Per frame and scene object, a glitch frame is *found* when
:func:`glitch_frames` marks it; recall is over the true glitch frames, precision over the
marked ones, and "during manipulations" restricts the truth to glitches of an object that a
manipulation moves or carries at that time (the hard case: the box travels on).

Run (the sets of bench_mining_fidelity.py's docstring)::

    python tests/benchmarks/bench_glitches.py --corpus /tmp/h/s7001 /tmp/h/s8001
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from gstl.frames import read_frame_table
from gstl.mining.glitches import glitch_frames

#: the longest glitch read as one, in frames: the miner's default --bridge (49/30 s) at 30 fps
LONGEST = 49


def score(folder: Path) -> dict[str, int]:
    """Frame counts of one corpus folder: truth, marked, hits, and the same during moves."""
    out = dict(truth=0, marked=0, hits=0, moving=0, moving_hits=0)
    for truth_file in sorted(folder.glob("*.truth.json")):
        truth = json.loads(truth_file.read_text(encoding="utf-8"))
        table = read_frame_table(truth_file.with_name(
            truth_file.name.removesuffix(".truth.json") + ".csv"))
        marked = glitch_frames(table, LONGEST, {"hand"})
        true = np.zeros_like(marked)
        moving = np.zeros_like(marked)
        for g in truth["noise"]["glitches"]:
            k = table.objects.index(g["object"])
            true[g["first"] - 1:g["last"], k] = True
            for m in truth["manipulations"]:
                if (m["kind"] != "held" and g["object"] in (m["object"], *m["carried"])
                        and g["first"] <= m["last"] and g["last"] >= m["first"]):
                    moving[g["first"] - 1:g["last"], k] = True
        out["truth"] += int(true.sum())
        out["marked"] += int(marked.sum())
        out["hits"] += int((marked & true).sum())
        out["moving"] += int(moving.sum())
        out["moving_hits"] += int((marked & moving).sum())
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", type=Path, nargs="+", required=True,
                        help="folders of TAKE.csv + TAKE.truth.json (gstl corpus)")
    args = parser.parse_args()
    total: dict[str, int] = {}
    for folder in args.corpus:
        counts = score(folder)
        for key, value in counts.items():
            total[key] = total.get(key, 0) + value
        print(f"{folder}: {counts}")
    print(f"all: recall {total['hits'] / max(1, total['truth']):.3f}, precision "
          f"{total['hits'] / max(1, total['marked']):.3f}, during manipulations "
          f"{total['moving_hits'] / max(1, total['moving']):.3f}")


if __name__ == "__main__":
    main()
