"""Writes table.csv: a hand-made frame table of the table-setting scene (metres, 120 frames).

The cup starts behind the plate (y grows away from the camera), the hand reaches it (frames
0-29), grasps it (30-39), lifts it (40-59), carries it forward over the plate (60-79), lowers it
onto the plate (80-89), lets go (90-99) and withdraws (100-119). Fork left of the plate, spoon
right of it, everything on the table. Run ``python data/examples/make_table.py`` to rebuild.
"""

from __future__ import annotations

from pathlib import Path

FRAMES = 120
STILL = {
    "table_1": ("table", (-0.60, 0.60, 0.20, 1.00, 0.00, 0.75)),
    "plate_1": ("plate", (-0.12, 0.12, 0.40, 0.64, 0.75, 0.77)),
    "fork_1": ("fork", (-0.18, -0.15, 0.42, 0.60, 0.75, 0.76)),
    "spoon_1": ("spoon", (0.15, 0.17, 0.42, 0.60, 0.75, 0.76)),
}
CUP = (0.08, 0.08, 0.10)  # size x, y, z
HAND = (0.08, 0.10, 0.06)


def lerp(a: tuple, b: tuple, u: float) -> tuple:
    return tuple(p + (q - p) * u for p, q in zip(a, b, strict=True))


def path(keys: list[tuple[int, tuple]], t: int) -> tuple:
    """Piecewise-linear position (x0, y0, z0) through key frames."""
    for (t0, p0), (t1, p1) in zip(keys, keys[1:], strict=False):
        if t0 <= t <= t1:
            return lerp(p0, p1, (t - t0) / (t1 - t0))
    return keys[-1][1]


CUP_KEYS = [(0, (-0.04, 0.68, 0.75)), (39, (-0.04, 0.68, 0.75)), (59, (-0.04, 0.68, 0.87)),
            (79, (-0.04, 0.48, 0.87)), (89, (-0.04, 0.48, 0.77)), (119, (-0.04, 0.48, 0.77))]
HAND_KEYS = [(0, (0.30, 0.20, 0.90)), (29, (0.045, 0.67, 0.77)), (39, (0.045, 0.67, 0.77)),
             (59, (0.045, 0.67, 0.89)), (79, (0.045, 0.47, 0.89)), (89, (0.045, 0.47, 0.79)),
             (99, (0.045, 0.47, 0.79)), (119, (0.30, 0.20, 0.90))]


def box(origin: tuple, size: tuple) -> tuple:
    x, y, z = origin
    return (x, x + size[0], y, y + size[1], z, z + size[2])


def main() -> None:
    lines = ["frame,object,type,x0,x1,y0,y1,z0,z1"]
    for t in range(FRAMES):
        objects = dict(STILL)
        objects["cup_1"] = ("cup", box(path(CUP_KEYS, t), CUP))
        objects["hand_1"] = ("hand", box(path(HAND_KEYS, t), HAND))
        for name in sorted(objects):
            typ, b = objects[name]
            lines.append(",".join([str(t), name, typ, *(f"{v:.4f}" for v in b)]))
    Path(__file__).with_name("table.csv").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
