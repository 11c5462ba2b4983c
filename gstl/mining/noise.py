"""A take's own measurement noise, and the thresholds that follow it.

The defaults of the hysteresis margins (``margin``, ``tol_margin``), of the support band
(``rest``) and of the motion threshold (``speed``) are derived from the jitter of real RGB-D
recordings: a still box centre changes from frame to frame with a 95th percentile of 0.5 / 1.7
/ 0.6 cm in x / y / z (:data:`STEP_P95`). Each is a multiple of that jitter, so a take that
jitters k times as much needs them k times as wide: at 2.5 times the jitter the smoothed speed
of a still object, or of a hand against the object it holds, passes 6 cm/s now and then, and
one manipulation falls into several episodes (held-out takes at 2.5 times the noise: episode
precision 0.83 with the defaults, 0.89 with the motion threshold scaled).

The grasp's release margin (``contact_margin``) is not scaled: a grasp ends where the gap
exceeds it *while the hand moves away* (faster than ``speed``, which is scaled), so a jittering
gap alone releases nothing; widened, it only keeps a hand engaged with the neighbours of what it
holds (at 1.5 times the noise, episode recall fell from 0.98 to 0.94).

**The estimate.** Per axis, the robust standard deviation of the frame-to-frame change of the
scene objects' box centres: 1.4826 times the median absolute change (a move, a glitch or a lost
detection is a minority of the frames and does not shift a median). The take's **noise scale**
is the largest ratio, over the axes, of that estimate to the measured figure's
(``STEP_P95 / 1.96``, a Gaussian's 95th percentile), and never below 1: a take cleaner than the
figures (the bundled demonstrations have no jitter at all) keeps the defaults, which are also
what the rest of the settings (the contact distance, the reach) were derived with.
Agents are not read: a hand moves on its own, often.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import numpy as np

from gstl.errors import GstlError
from gstl.frames import FrameTable

#: Frame-to-frame 95th percentile of a still box centre (metres, x / y / z), measured.
STEP_P95 = (0.005, 0.017, 0.006)
#: The standard deviation of that change (a Gaussian's 95th percentile is 1.96 σ).
STEP_STD = tuple(p / 1.96 for p in STEP_P95)
#: The settings scaled by the noise scale (the others are not derived from the jitter).
SCALED = ("margin", "tol_margin", "speed", "rest")
#: About this many frame-to-frame changes are read (at evenly spread frames of a longer table).
SAMPLE = 100_000


def step_std(centre: np.ndarray, scene: Sequence[int]) -> np.ndarray | None:
    """Per axis, 1.4826 × the median absolute frame-to-frame change of the centres
    ``centre[t, k, 3]`` of the objects ``scene``; None when no change is seen."""
    if not len(scene) or centre.shape[0] < 2:
        return None
    steps = centre.shape[0] - 1
    # a long table: the changes at evenly spread frames are as good an estimate
    take = min(steps, max(1, SAMPLE // len(scene)))
    frames = np.unique(np.linspace(0, steps - 1, take).astype(int))
    objects = list(scene)
    with np.errstate(invalid="ignore"):
        change = np.abs(centre[frames + 1][:, objects] - centre[frames][:, objects])
    change = change.reshape(-1, 3)
    change = change[~np.isnan(change).any(axis=1)]
    if not len(change):
        return None
    return 1.4826 * np.median(change, axis=0)


def noise_scale(table: FrameTable, agents: Iterable[str] = ()) -> float:
    """How many times the measured jitter the take's scene objects show (at least 1)."""
    skip = frozenset(agents)
    scene = [k for k, t in enumerate(table.types) if t not in skip]
    b = table.boxes
    own = step_std((b[..., 0::2] + b[..., 1::2]) / 2, scene)
    if own is None:
        return 1.0
    return float(max(1.0, np.max(own / np.asarray(STEP_STD))))


def check_measurable(table: FrameTable, agents: Iterable[str], eps: float) -> None:
    """Refuse a table whose still objects jitter by more than ε from frame to frame.

    At that noise no relation within ε can be told from noise, and the take's noise scale only
    widens the margins it scales, not ε, δ or the contact distance: a table in millimetres
    (noise scale 1,040) or centimetres (104) was mined, silently, into episodes that are not
    there. The bound is ε itself, not a tuned figure: the held-out corpora's noisiest setting
    (``gstl corpus --noise 5``) jitters by 4.1-4.4 cm in y, the real recordings by 0.9 cm."""
    skip = frozenset(agents)
    scene = [k for k, t in enumerate(table.types) if t not in skip]
    b = table.boxes
    own = step_std((b[..., 0::2] + b[..., 1::2]) / 2, scene)
    if own is None or not np.max(own) > eps:
        return
    axis = int(np.argmax(own))
    raise GstlError(
        f"the scene objects' boxes jitter by {own[axis]:.3g} from frame to frame in "
        f"{'xyz'[axis]} (robust std), more than eps = {eps:g}: no relation within eps can be "
        "measured; a frame table is in metres (millimetres or centimetres?)",
        file=table.source)
