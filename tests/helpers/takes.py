"""Frame tables of hands over a table, written with numpy (30 fps, metres): every box jitters
as a real RGB-D detector's do (AR(1) noise per axis with std 0.3/0.9/0.5 cm, frame-to-frame 95th
percentile about 0.5/1.7/0.6 cm) and drifts slowly. Shared by the mining tests."""

from __future__ import annotations

import numpy as np

from gstl.frames import FrameTable
from gstl.ontology import parse_ontology

ONTOLOGY = parse_ontology("""
tool : scene
body_part : scene
cup : tool
plate : tool
spoon : tool
bowl : tool
whisk : tool
hand : body_part
""")
FPS = 30.0
N = 600
STD = np.array([0.003, 0.009, 0.005])
RHO = np.array([0.64, 0.53, 0.81])  # frame-to-frame 95th percentile ≈ 0.5/1.7/0.6 cm

Box = tuple[float, float, float, float, float, float]
CUP: Box = (0.40, 0.48, 0.40, 0.48, 0.0, 0.10)
SPOON: Box = (0.34, 0.36, 0.38, 0.50, 0.0, 0.02)  # 4 cm left of the cup
PLATE: Box = (0.60, 0.80, 0.36, 0.52, 0.0, 0.02)
SPOON_RIGHT_OF_PLATE: Box = (0.84, 0.86, 0.38, 0.50, 0.0, 0.02)
BOWL: Box = (0.10, 0.25, 0.70, 0.85, 0.0, 0.08)
WHISK: Box = (0.27, 0.29, 0.72, 0.84, 0.0, 0.03)  # 2 cm right of the bowl
FAR: Box = (1.20, 1.28, 0.10, 0.18, 0.30, 0.38)


class Take:
    """Boxes per object over N frames, written piece by piece, then jittered."""

    def __init__(self, layout: dict[str, tuple[str, Box]]) -> None:
        self.types = {name: typ for name, (typ, _) in layout.items()}
        self.boxes = {name: np.tile(np.array(box, float), (N, 1))
                      for name, (_, box) in layout.items()}

    def hold(self, name: str, first: int, last: int, box: Box) -> None:
        self.boxes[name][first:last + 1] = box

    def glide(self, name: str, first: int, last: int, a: Box, b: Box) -> None:
        s = np.linspace(0.0, 1.0, last - first + 1)[:, None]
        self.boxes[name][first:last + 1] = np.array(a) + s * (np.array(b) - np.array(a))

    def after(self, name: str, first: int, box: Box) -> None:
        self.boxes[name][first:] = box

    def table(self, seed: int = 0) -> FrameTable:
        rng = np.random.default_rng(seed)
        names = sorted(self.boxes)
        out = np.empty((N, len(names), 6))
        for k, name in enumerate(names):
            noise = np.zeros((N, 3))
            for t in range(1, N):
                noise[t] = RHO * noise[t - 1] + np.sqrt(1 - RHO ** 2) * STD * rng.normal(size=3)
            noise += np.linspace(0, 1, N)[:, None] * rng.uniform(-0.003, 0.003, 3)  # slow drift
            out[:, k] = self.boxes[name] + np.repeat(noise, 2, axis=1)
        return FrameTable(1, tuple(names), tuple(self.types[n] for n in names), out)


def grip(box: Box) -> Box:
    """A hand box closing over the top of ``box`` (overlapping it by 1 cm)."""
    cx, cy = (box[0] + box[1]) / 2, (box[2] + box[3]) / 2
    return (cx - 0.04, cx + 0.04, cy - 0.04, cy + 0.04, box[5] - 0.01, box[5] + 0.07)


def lifted(box: Box, dz: float) -> Box:
    return (box[0], box[1], box[2], box[3], box[4] + dz, box[5] + dz)


def carry(take: Take, hand: str, obj: str, first: int, start: Box, end: Box,
          riders: tuple[str, ...] = (), up: float = 0.1) -> int:
    """Approach, grasp, lift, carry, put down, release, leave; returns the last frame."""
    offsets = {r: np.array(take.boxes[r][first]) - np.array(start) for r in riders}
    take.glide(hand, first, first + 19, FAR, grip(start))
    take.hold(hand, first + 20, first + 39, grip(start))
    path = [(first + 40, first + 59, start, lifted(start, up)),
            (first + 60, first + 99, lifted(start, up), lifted(end, up)),
            (first + 100, first + 119, lifted(end, up), end)]
    for a, b, x, y in path:
        take.glide(obj, a, b, x, y)
        take.glide(hand, a, b, grip(x), grip(y))
        for r, off in offsets.items():
            take.glide(r, a, b, tuple(np.array(x) + off), tuple(np.array(y) + off))
    take.after(obj, first + 120, end)
    for r, off in offsets.items():
        take.after(r, first + 120, tuple(np.array(end) + off))
    take.hold(hand, first + 120, first + 139, grip(end))
    take.glide(hand, first + 140, first + 159, grip(end), FAR)
    take.after(hand, first + 160, FAR)
    return first + 159
