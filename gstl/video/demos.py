"""The six bundled table-setting demonstrations, as data.

Both approaches start from the paper's layout: cup behind the plate (s1), fork left of the cup
(s2), spoon left of the fork (s3). Approach A (demos 1–3) places the spoon right of the plate,
then the fork left of it, then the cup on it. Approach B (demos 4–6) puts the cup on the plate,
moves the plate (carrying the cup) so that the fork ends up left of it, then the spoon right of
it. The goal is the paper's: cup on top of plate, fork left of plate, spoon right of plate.

Gaps between intended neighbours lie in [0.02, 0.03] m, below ε = 0.05 m; the hand holds an
object so that it stays more than ε from every other object, so the hand terms of consecutive
moves are separate runs. Each demo differs in speed, pauses and positions (seeded).
"""

from __future__ import annotations

import numpy as np

from gstl.errors import GstlError
from gstl.video.camera import Camera
from gstl.video.synth import TRAVEL_Z, Move, ObjectSpec, Script

PLATE = ("cylinder", (0.13, 0.02))
CUP = ("cylinder", (0.045, 0.10))
FORK = ("box", (0.18, 0.035, 0.02))
SPOON = ("box", (0.17, 0.035, 0.02))

COLORS = {  # BGR
    "cup": (40, 35, 190),
    "plate": (190, 110, 30),
    "fork": (50, 160, 40),
    "spoon": (160, 40, 150),
}

SPEEDS = {1: 1.0, 2: 0.8, 3: 1.25, 4: 0.9, 5: 1.15, 6: 1.05}
N_DEMOS = 6


def _spec(name: str, kind: tuple, x: float, y: float, z: float = 0.0) -> ObjectSpec:
    type_ = name.split("_")[0]
    return ObjectSpec(name, type_, kind[0], kind[1], COLORS[type_], (x, y, z))


def initial_layout(rng: np.random.Generator) -> dict[str, ObjectSpec]:
    """Cup behind the plate, fork left of the cup, spoon left of the fork."""
    u = rng.uniform
    px, py = u(-0.02, 0.02), 0.30 + u(-0.015, 0.015)
    cx = px + u(-0.015, 0.015)
    cy = py + 0.13 + u(0.02, 0.03) + 0.045
    fork_y = cy + 0.045 - 0.015 + u(-0.003, 0.003)
    fork_x = cx - 0.045 - u(0.02, 0.03) - 0.09
    spoon_y = fork_y + u(-0.004, 0.004)
    spoon_x = fork_x - 0.09 - u(0.02, 0.03) - 0.085
    return {
        "plate_1": _spec("plate_1", PLATE, px, py),
        "cup_1": _spec("cup_1", CUP, cx, cy),
        "fork_1": _spec("fork_1", FORK, fork_x, fork_y),
        "spoon_1": _spec("spoon_1", SPOON, spoon_x, spoon_y),
    }


def _timing(rng: np.random.Generator, speed: float) -> dict[str, float]:
    base = {"reach": 1.2, "descend": 0.5, "grip": 0.4, "lift": 0.5, "carry": 1.4,
            "lower": 0.5, "release": 0.4, "rise": 0.4, "back": 1.0}
    return {k: round(v / speed * rng.uniform(0.9, 1.1), 3) for k, v in base.items()}


def demo_script(number: int) -> Script:
    """Demo 1–3: approach A; 4–6: approach B."""
    if not 1 <= number <= N_DEMOS:
        raise ValueError(f"there are {N_DEMOS} bundled demos, not {number}")
    rng = np.random.default_rng(1000 + number)
    layout = initial_layout(rng)
    u = rng.uniform
    plate, fork = layout["plate_1"].position, layout["fork_1"].position
    r = PLATE[1][0]
    moves: list[tuple[str, tuple[float, float], str | None, str]] = []
    if number <= 3:
        moves.append(("spoon_1", (plate[0] + r + u(0.02, 0.03) + 0.085, plate[1] + u(-.015, .015)),
                      None, "spoon right of plate"))
        moves.append(("fork_1", (plate[0] - r - u(0.02, 0.03) - 0.09, plate[1] + u(-.015, .015)),
                      None, "fork left of plate"))
        moves.append(("cup_1", (plate[0] - 0.01 + u(-.005, .005), plate[1] + u(-.005, .005)),
                      "plate_1", "cup on top of plate"))
        approach = "A"
    else:
        moves.append(("cup_1", (plate[0] - 0.01 + u(-.005, .005), plate[1] + u(-.005, .005)),
                      "plate_1", "cup on top of plate"))
        new_x = fork[0] + 0.09 + u(0.02, 0.03) + r
        new_y = fork[1] + u(-0.01, 0.01)
        moves.append(("plate_1", (new_x, new_y), None, "fork left of plate"))
        moves.append(("spoon_1", (new_x + r + u(0.02, 0.03) + 0.085, new_y + u(-0.01, 0.01)),
                      None, "spoon right of plate"))
        approach = "B"
    speed = SPEEDS[number]
    t = round(u(1.0, 2.0), 3)
    built = []
    for obj, to, onto, relation in moves:
        move = Move(obj, (round(to[0], 4), round(to[1], 4)), onto, t, relation=relation,
                    **_timing(rng, speed))
        built.append(move)
        t = round(move.end + u(0.6, 2.5), 3)
    duration = round(built[-1].end + u(1.0, 2.0), 3)
    objects = tuple(layout[k] for k in ("plate_1", "cup_1", "fork_1", "spoon_1"))
    objects = tuple(ObjectSpec(o.name, o.type, o.shape, o.size, o.color,
                               tuple(round(v, 4) for v in o.position)) for o in objects)
    rest = (round(0.42 + u(-0.02, 0.02), 4), 0.72, 0.18)
    return Script(f"demo{number}", objects, tuple(built), duration, rest, approach)


def unset_script() -> Script:
    """The unset table (demo 1's initial layout) without a hand: the planner's initial scene."""
    demo = demo_script(1)
    return Script("unset", demo.objects, (), 1.0, None, "")


BOOK = ("box", (0.24, 0.18, 0.03))  # grey: no colour of the bundled profile


def occlusion_script(camera: Camera, colors: dict[str, tuple[int, int, int]] | None = None,
                     carried: str = "spoon") -> Script:
    """A hand carries the spoon (``carried="book"``: a grey book, which nothing detects)
    across the view in front of the cup, which stands behind the plate and is never touched:
    between the camera and the cup for part of the carry. The spoon hides the cup in part, the
    book wholly for a few frames.

    The carry path (at the hand's travel height) is placed on the line of sight from
    ``camera`` to the cup's centre, so the occlusion happens for any camera pose that sees the
    table; ``colors`` replaces the palette by type (BGR).
    """
    if carried not in ("spoon", "book"):
        raise ValueError(f"carried {carried!r}: expected 'spoon' or 'book'")
    palette = {**COLORS, "book": (95, 90, 90), **(colors or {})}
    cup_x, cup_y = 0.0, 0.475
    centre = np.array([cup_x, cup_y, CUP[1][1] / 2])
    eye = np.asarray(camera.position, float)
    height = TRAVEL_Z  # the spoon hangs from the hand's bottom: its top is there
    s = (eye[2] - height) / (eye[2] - centre[2])
    if not 0 < s < 1:  # a user's camera (--pitch), so a user error, not an internal one
        raise GstlError(f"the camera ({eye[2]:.2f} m high) is not above the hand's travel "
                        f"height ({height:.2f} m): the occlusion demo needs a larger --pitch")
    x, y = eye[:2] + s * (centre[:2] - eye[:2])

    def spec(name: str, kind: tuple, px: float, py: float) -> ObjectSpec:
        type_ = name.split("_")[0]
        return ObjectSpec(name, type_, kind[0], kind[1], palette[type_],
                          (round(px, 4), round(py, 4), 0.0))

    gap = 0.025  # between the cup and the plate, as in the bundled demos (below ε)
    objects = (spec("plate_1", PLATE, cup_x, cup_y - CUP[1][0] - PLATE[1][0] - gap),
               spec("cup_1", CUP, cup_x, cup_y),
               spec(f"{carried}_1", SPOON if carried == "spoon" else BOOK, x - 0.34, y))
    move = Move(f"{carried}_1", (round(x + 0.34, 4), round(y, 4)), None, 0.0, reach=0.6,
                descend=0.3, grip=0.2, lift=0.3, carry=1.6, lower=0.3, release=0.2, rise=0.3,
                back=0.5, relation=f"{carried} passes in front of the cup")
    rest = (round(x - 0.34, 4), round(y, 4), TRAVEL_Z)
    name = "occlusion" if carried == "spoon" else "occlusion_full"
    return Script(name, objects, (move,), round(move.end + 0.2, 3), rest, "")
