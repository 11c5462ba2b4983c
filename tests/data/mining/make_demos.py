"""Write the hand-made table-setting demonstrations used by the mining tests.

Two approaches from the paper's Section 7.1.2, in metres at 10 fps (x left→right, y front→back,
z up). Initially the cup is behind the plate, the fork left of the cup and the spoon left of the
fork; at the end the cup is on the plate, the fork left of it and the spoon right of it.

- approach A (``approach_a.csv``): spoon, fork, cup;
- approach B (``approach_b.csv``): cup, plate (slid back and left, so the fork ends left of it),
  spoon.

The hand goes far away between moves. Each move: the hand descends next to the object, holds,
lifts it (or slides it, for the plate), carries it, puts it down, holds, leaves.
Run ``python tests/data/mining/make_demos.py`` to regenerate; the output is deterministic.
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

FPS = 10
FAR = (0.95, 1.05, -0.30, -0.20, 0.30, 0.40)  # where the hand waits

Box = tuple[float, float, float, float, float, float]

PLATE: Box = (0.40, 0.60, 0.20, 0.40, 0.0, 0.02)
CUP: Box = (0.38, 0.44, 0.44, 0.50, 0.0, 0.10)
FORK: Box = (0.31, 0.33, 0.42, 0.54, 0.0, 0.015)
SPOON: Box = (0.235, 0.26, 0.43, 0.53, 0.0, 0.012)

CUP_ON_PLATE: Box = (0.47, 0.53, 0.27, 0.33, 0.02, 0.12)
FORK_LEFT_OF_PLATE: Box = (0.35, 0.37, 0.24, 0.36, 0.0, 0.015)
SPOON_RIGHT_OF_PLATE: Box = (0.63, 0.655, 0.25, 0.35, 0.0, 0.012)

# approach B: the plate slides back and left until the (unmoved) fork is left of it
PLATE_MOVED: Box = (0.36, 0.56, 0.40, 0.60, 0.0, 0.02)
CUP_ON_MOVED_PLATE: Box = (0.43, 0.49, 0.47, 0.53, 0.02, 0.12)
SPOON_RIGHT_OF_MOVED_PLATE: Box = (0.59, 0.615, 0.45, 0.55, 0.0, 0.012)


def shift(box: Box, dx: float = 0.0, dy: float = 0.0, dz: float = 0.0) -> Box:
    x0, x1, y0, y1, z0, z1 = box
    return (x0 + dx, x1 + dx, y0 + dy, y1 + dy, z0 + dz, z1 + dz)


def lerp(a: Box, b: Box, s: float) -> Box:
    return tuple(u + (v - u) * s for u, v in zip(a, b, strict=True))  # type: ignore[return-value]


def hand_above(box: Box) -> Box:
    """A hand box 1 cm above the middle of ``box``."""
    cx, cy = (box[0] + box[1]) / 2, (box[2] + box[3]) / 2
    return (cx - 0.04, cx + 0.04, cy - 0.04, cy + 0.04, box[5] + 0.01, box[5] + 0.09)


def hand_in_front(box: Box) -> Box:
    """A hand box 1 cm in front of ``box`` (to push or slide it)."""
    cx = (box[0] + box[1]) / 2
    return (cx - 0.04, cx + 0.04, box[2] - 0.09, box[2] - 0.01, 0.0, 0.05)


class Demo:
    def __init__(self, layout: dict[str, Box]) -> None:
        self.layout = dict(layout)
        self.hand: Box = FAR
        self.frames: list[dict[str, Box]] = []

    def snap(self, n: int = 1) -> None:
        for _ in range(n):
            self.frames.append({**self.layout, "hand_1": self.hand})

    def idle(self, n: int) -> None:
        self.hand = FAR
        self.snap(n)

    def move(self, obj: str, target: Box, *, slide: bool = False, carry: tuple[str, ...] = ()
             ) -> None:
        """One hand action: approach, hold, lift, carry, put down, hold, leave."""
        start = self.layout[obj]
        grip = hand_in_front if slide else hand_above
        offsets = {o: tuple(v - s for v, s in zip(self.layout[o], start, strict=True))
                   for o in carry}

        def place(box: Box) -> None:
            self.layout[obj] = box
            for o, off in offsets.items():
                self.layout[o] = tuple(b + d for b, d in zip(box, off, strict=True))
            self.hand = grip(box)

        high = shift(grip(start), dz=0.2)
        for s in (0.0, 0.25, 0.5, 0.75, 1.0):  # descend next to the object
            self.hand = lerp(high, grip(start), s)
            self.snap()
        place(start)
        self.snap(5)  # grasp
        if slide:
            for k in range(1, 16):
                place(lerp(start, target, k / 15))
                self.snap()
        else:
            up = shift(start, dz=0.25)
            over = shift(target, dz=0.25 + start[4] - target[4])
            for k in range(1, 6):
                place(lerp(start, up, k / 5))
                self.snap()
            for k in range(1, 11):
                place(lerp(up, over, k / 10))
                self.snap()
            for k in range(1, 6):
                place(lerp(over, target, k / 5))
                self.snap()
        place(target)
        self.snap(5)  # release
        low = grip(target)
        for s in (0.25, 0.5, 0.75, 1.0):  # leave upwards
            self.hand = lerp(low, shift(low, dz=0.2), s)
            self.snap()
        self.idle(10)


INITIAL = {"plate_1": PLATE, "cup_1": CUP, "fork_1": FORK, "spoon_1": SPOON}
TYPES = {"plate_1": "plate", "cup_1": "cup", "fork_1": "fork", "spoon_1": "spoon",
         "hand_1": "hand"}


def approach_a() -> Demo:
    demo = Demo(INITIAL)
    demo.idle(12)
    demo.move("spoon_1", SPOON_RIGHT_OF_PLATE)
    demo.move("fork_1", FORK_LEFT_OF_PLATE)
    demo.move("cup_1", CUP_ON_PLATE)
    demo.idle(8)
    return demo


def approach_b() -> Demo:
    demo = Demo(INITIAL)
    demo.idle(12)
    demo.move("cup_1", CUP_ON_PLATE)
    demo.move("plate_1", PLATE_MOVED, slide=True, carry=("cup_1",))
    demo.move("spoon_1", SPOON_RIGHT_OF_MOVED_PLATE)
    demo.idle(8)
    return demo


def write(demo: Demo, path: Path) -> None:
    with open(path, "w", newline="") as handle:
        out = csv.writer(handle, lineterminator="\n")
        out.writerow(["frame", "object", "type", "x0", "x1", "y0", "y1", "z0", "z1"])
        for t, frame in enumerate(demo.frames, start=1):
            for obj in sorted(frame):
                out.writerow([t, obj, TYPES[obj], *(f"{v:.4f}" for v in frame[obj])])
    path.with_suffix(".json").write_text(json.dumps({"fps": FPS}) + "\n")


def main(folder: Path) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    write(approach_a(), folder / "approach_a.csv")
    write(approach_b(), folder / "approach_b.csv")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent)
