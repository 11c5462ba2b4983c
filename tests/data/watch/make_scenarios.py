"""Render the recorded executions the watch tests follow, with ``gstl synth``, and preprocess them.

Each scenario is a synth script (data: objects, the hand's moves, their timings) on a layout of
its own seed, so none is a bundled demo. It is rendered by ``gstl synth --script`` (320x240,
10 fps, depth at full size), preprocessed by ``gstl preprocess`` with the bundled colour profile,
and the frame table plus the synth sidecar (fps, script, each move's key frames: the ground
truth) are written here as ``<name>.csv`` and ``<name>.json``. Videos and depth are not kept
(megabytes); rerun to get them::

    python tests/data/watch/make_scenarios.py [--keep DIR]

Deterministic (seeded layouts, deterministic renderer). The scenarios, against the demo's plan
(spoon, fork, cup; approach A of the bundled demos):

- ``follows``: spoon, fork, cup, as planned;
- ``fork_back``: spoon, fork, then someone puts the fork back where it was, then the cup;
- ``fork_back_redo``: as ``fork_back``, then the fork is moved to the plate again, then the cup;
- ``slow_cup``: spoon, fork, then a cup move whose carry takes 28 s (the deadline passes);
- ``unplanned``: approach B: cup, plate (carrying the cup, so the fork ends left of it), spoon;
- ``fork_drift``: spoon, fork, then someone slides the fork further left, still within ε of the
  plate (its margin shrinks to a millimetre or two), then the cup.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT))

from gstl.video.demos import PLATE, initial_layout  # noqa: E402
from gstl.video.synth import Move, Script  # noqa: E402

FPS = 10
SIZE = "320x240"
PLATE_R = PLATE[1][0]

#: phase lengths of a move at speed 1 (the bundled demos' base timing)
BASE = {"reach": 1.2, "descend": 0.5, "grip": 0.4, "lift": 0.5, "carry": 1.4, "lower": 0.5,
        "release": 0.4, "rise": 0.4, "back": 1.0}


def timing(speed: float, **override: float) -> dict[str, float]:
    out = {k: round(v / speed, 3) for k, v in BASE.items()}
    out.update(override)
    return out


def layout(seed: int):
    rng = np.random.default_rng(seed)
    objects = initial_layout(rng)
    return objects, rng


def approach_a(objects, rng) -> dict[str, tuple[float, float]]:
    """Where approach A puts the spoon, fork and cup (as the bundled demos do)."""
    plate = objects["plate_1"].position
    u = rng.uniform
    return {
        "spoon_1": (plate[0] + PLATE_R + u(0.02, 0.03) + 0.085, plate[1] + u(-.01, .01)),
        "fork_1": (plate[0] - PLATE_R - u(0.02, 0.03) - 0.09, plate[1] + u(-.01, .01)),
        "cup_1": (plate[0] - 0.01 + u(-.005, .005), plate[1] + u(-.005, .005)),
    }


def sequence(moves: list[tuple], start: float = 1.2, pause: float = 0.7) -> tuple[Move, ...]:
    """Moves one after the other: (object, to, onto, relation, timing)."""
    out, t = [], start
    for obj, to, onto, relation, phases in moves:
        slide = phases.pop("slide", False)
        move = Move(obj, (round(to[0], 4), round(to[1], 4)), onto, round(t, 3),
                    relation=relation, slide=slide, **phases)
        out.append(move)
        t = move.end + pause
    return tuple(out)


def script(name: str, objects, moves: tuple[Move, ...]) -> Script:
    ordered = tuple(objects[k] for k in ("plate_1", "cup_1", "fork_1", "spoon_1"))
    ordered = tuple(replace(o, position=tuple(round(v, 4) for v in o.position)) for o in ordered)
    return Script(name, ordered, moves, round(moves[-1].end + 1.5, 3), (0.42, 0.72, 0.18), "A")


def scenarios() -> list[Script]:
    out = []
    # follows the plan
    objects, rng = layout(2101)
    to = approach_a(objects, rng)
    out.append(script("follows", objects, sequence([
        ("spoon_1", to["spoon_1"], None, "spoon right of plate", timing(1.1)),
        ("fork_1", to["fork_1"], None, "fork left of plate", timing(1.1)),
        ("cup_1", to["cup_1"], "plate_1", "cup on top of plate", timing(1.1))])))
    # the fork put back where it was (then the plan goes on; or the fork is moved again)
    for name, seed, redo in (("fork_back", 2102, False), ("fork_back_redo", 2103, True)):
        objects, rng = layout(seed)
        to = approach_a(objects, rng)
        home = objects["fork_1"].position[:2]
        steps = [("spoon_1", to["spoon_1"], None, "spoon right of plate", timing(1.25)),
                 ("fork_1", to["fork_1"], None, "fork left of plate", timing(1.25)),
                 ("fork_1", home, None, "fork back left of cup", timing(1.25))]
        if redo:
            steps.append(("fork_1", to["fork_1"], None, "fork left of plate", timing(1.25)))
        steps.append(("cup_1", to["cup_1"], "plate_1", "cup on top of plate", timing(1.25)))
        out.append(script(name, objects, sequence(steps)))
    # the cup carried slowly: the deadline passes
    objects, rng = layout(2104)
    to = approach_a(objects, rng)
    out.append(script("slow_cup", objects, sequence([
        ("spoon_1", to["spoon_1"], None, "spoon right of plate", timing(1.2)),
        ("fork_1", to["fork_1"], None, "fork left of plate", timing(1.2)),
        ("cup_1", to["cup_1"], "plate_1", "cup on top of plate", timing(1.2, carry=28.0))])))
    # approach B: the cup first (planned last), then the plate (unplanned; makes the fork move
    # unnecessary), then the spoon
    objects, rng = layout(2105)
    plate, fork = objects["plate_1"].position, objects["fork_1"].position
    u = rng.uniform
    new = (fork[0] + 0.09 + u(0.02, 0.03) + PLATE_R, fork[1] + u(-0.01, 0.01))
    spoon = (new[0] + PLATE_R + u(0.02, 0.03) + 0.085, new[1] + u(-0.01, 0.01))
    cup = (plate[0] - 0.01 + u(-.005, .005), plate[1] + u(-.005, .005))
    out.append(replace(script("unplanned", objects, sequence([
        ("cup_1", cup, "plate_1", "cup on top of plate", timing(1.15)),
        ("plate_1", new, None, "fork left of plate", timing(1.15)),
        ("spoon_1", spoon, None, "spoon right of plate", timing(1.15))])), approach="B"))
    # the fork slid further left, its gap to the plate 3.6 cm in truth (preprocessing at this
    # size sees about 1 cm more: 4.7 cm, within ε = 5 cm): still left of the plate, barely
    objects, rng = layout(2106)
    to = approach_a(objects, rng)
    plate = objects["plate_1"].position
    drifted = (plate[0] - PLATE_R - 0.036 - 0.09, to["fork_1"][1])
    out.append(script("fork_drift", objects, sequence([
        ("spoon_1", to["spoon_1"], None, "spoon right of plate", timing(1.2)),
        ("fork_1", to["fork_1"], None, "fork left of plate", timing(1.2)),
        ("fork_1", drifted, None, "fork slid left, still left of plate",
         timing(1.2, carry=3.0, slide=True)),
        ("cup_1", to["cup_1"], "plate_1", "cup on top of plate", timing(1.2))])))
    return out


def gstl(*args: str) -> None:
    subprocess.run([sys.executable, "-m", "gstl.cli", "-q", *args], check=True, cwd=ROOT)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", type=Path, help="keep the rendered videos in this folder")
    parser.add_argument("--only", nargs="*", help="scenario names (default: all)")
    args = parser.parse_args()
    work = args.keep or Path(tempfile.mkdtemp(prefix="watch_scenarios_"))
    profile = ROOT / "data" / "table_setting" / "profile.json"
    for item in scenarios():
        if args.only and item.name not in args.only:
            continue
        folder = work / item.name
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"{item.name}_script.json"
        path.write_text(json.dumps(item.to_dict(), indent=1) + "\n")
        gstl("synth", "--script", str(path), "--size", SIZE, "--depth-step", "1",
             "--fps", str(FPS), "-o", str(folder))
        gstl("preprocess", str(folder / f"{item.name}.mp4"), "--profile", str(profile),
             "-o", str(HERE / f"{item.name}.csv"))
        sidecar = json.loads((folder / f"{item.name}.json").read_text())
        sidecar["frames_file"] = f"{item.name}.csv (gstl preprocess of {item.name}.mp4)"
        (HERE / f"{item.name}.json").write_text(json.dumps(sidecar, indent=1) + "\n")
        print(f"{item.name}: {sidecar['frames']} frames", flush=True)
    if args.keep is None:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
