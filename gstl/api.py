"""The small Python surface for embedding gstl in a robot stack.

``parse`` (text → formula), ``preprocess`` (RGB-D video → frame table), ``mine`` (frame tables →
domain theory), ``load`` (fact files → theory and problem), ``Planner`` (proposer ⇄ verifier),
``Monitor`` over a ``spatial_signal`` (formulas on the frames of a demonstration), ``Watcher``
(a plan's execution followed frame by frame). Each is a
thin layer over its module.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from gstl.frames import FrameTable, read_frame_table
from gstl.logic import parse
from gstl.monitor import Monitor
from gstl.ontology import Ontology, read_ontology
from gstl.planning.loop import Planner
from gstl.resources import data_dir
from gstl.space.graph import DEFAULT_EPS, DEFAULT_TOL, SpatialSignal, build_signal
from gstl.theory import load
from gstl.watch import Watcher

PathLike = str | os.PathLike[str]


def preprocess(video: PathLike, depth: PathLike | None = None, *, profile: PathLike,
               two_d: bool = False) -> FrameTable:
    """Detect, track and lift every frame of an RGB-D video (or a folder of images)."""
    from gstl.video.preprocess import find_depth, preprocess_video
    from gstl.video.profile import read_profile

    depth = depth if depth is not None else find_depth(video)
    return preprocess_video(video, depth, read_profile(profile), two_d=two_d).table


def ontology(path: PathLike | None = None) -> Ontology:
    """An ontology file, or the bundled table-setting one."""
    return read_ontology(path if path is not None else data_dir() / "ontology.txt")


def mine(tables: Sequence[FrameTable | PathLike], *, ontology: Ontology | PathLike | None = None,
         fps: Sequence[float] | float | None = None, **settings):
    """Mine a parametric domain theory; returns a ``MiningResult`` (``.theory``, ``.actions``,
    ``.legend``). ``settings`` are those of :class:`gstl.mining.generalise.Settings`."""
    from gstl.mining.generalise import DEFAULT_FPS, Settings, read_fps
    from gstl.mining.generalise import mine as _mine

    loaded = [t if isinstance(t, FrameTable) else read_frame_table(t) for t in tables]
    if isinstance(fps, int | float):
        rates = [float(fps)] * len(loaded)
    elif fps is None:
        rates = [(read_fps(t.source) if t.source and Path(t.source).exists() else None)
                 or DEFAULT_FPS for t in loaded]
    else:
        rates = list(fps)
    onto = ontology if isinstance(ontology, Ontology) else globals()["ontology"](ontology)
    return _mine(loaded, onto, fps=rates, settings=Settings(**settings))


def spatial_signal(table: FrameTable | PathLike, *,
                   ontology: Ontology | PathLike | None = None, eps: float = DEFAULT_EPS,
                   tol: float = DEFAULT_TOL) -> SpatialSignal:
    """The hierarchical graph of every frame of a frame table, for :class:`Monitor`."""
    frames = table if isinstance(table, FrameTable) else read_frame_table(table)
    onto = ontology if isinstance(ontology, Ontology) else globals()["ontology"](ontology)
    return build_signal(frames, onto, eps=eps, tol=tol)


__all__ = ["parse", "preprocess", "mine", "load", "Planner", "Monitor", "spatial_signal",
           "ontology", "Watcher"]
