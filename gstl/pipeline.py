"""The paper's whole story on one set of demonstrations: pixels to a verified, timed plan.

preprocess (every video → frame table) → mine (domain theory) → scene (initial scene from a
recording of the unset table; goal = what holds at the end of every demonstration) → plan
(proposer ⇄ verifier). Each stage's output is a file a person can open: :func:`write_outputs`
puts them in one folder.
"""

from __future__ import annotations

import json
import os
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from gstl.errors import GstlError, atomic_output
from gstl.frames import FrameTable, write_frame_table
from gstl.ontology import Ontology, read_ontology
from gstl.resources import data_dir
from gstl.theory import Problem, theory_to_facts

Progress = Callable[[str], None]


@dataclass(frozen=True)
class Recording:
    """One RGB-D video: colour, depth, and its frame rate."""

    video: Path
    depth: Path | None
    fps: float

    @property
    def name(self) -> str:
        return self.video.stem


@dataclass(frozen=True)
class Dataset:
    """Demonstrations of one domain plus a recording of the scene to plan from."""

    demos: tuple[Recording, ...]
    scene: Recording
    profile: Path
    ontology: Path


def _recording(video: Path) -> Recording:
    from gstl.video.preprocess import find_depth, video_fps

    if not video.is_file():
        raise GstlError("missing recording", file=video)
    return Recording(video, find_depth(video), video_fps(video) or 15.0)


def bundled() -> Dataset:
    """The six table-setting demonstrations shipped in ``data/table_setting``."""
    folder = data_dir() / "table_setting"
    demos = tuple(_recording(folder / f"demo{k}.mp4") for k in range(1, 7))
    return Dataset(demos, _recording(folder / "unset.mp4"), folder / "profile.json",
                   data_dir() / "ontology.txt")


# --------------------------------------------------------------------------- stages


def _preprocess_job(job: tuple[Recording, Path, Path | None]) -> FrameTable:
    """Module-level so that local processes and Dask workers can run it."""
    from gstl.video.preprocess import preprocess_video
    from gstl.video.profile import read_profile

    recording, profile, overlay = job
    return preprocess_video(recording.video, recording.depth, read_profile(profile),
                            overlay=overlay).table


def preprocess_all(recordings: Sequence[Recording], profile: Path, *, jobs: int = 1,
                   scheduler: str | None = None, overlay: Path | None = None
                   ) -> list[FrameTable]:
    """Frame tables of every recording, in order; ``overlay`` draws the first one's boxes."""
    from gstl.parallel import run_all

    work = [(r, profile, overlay if k == 0 else None) for k, r in enumerate(recordings)]
    return run_all(_preprocess_job, work, jobs=jobs, scheduler=scheduler)


@dataclass
class DemoRun:
    """Everything the demo computed, stage by stage."""

    dataset: Dataset
    tables: list[FrameTable]
    scene_table: FrameTable
    mining: object  # gstl.mining.generalise.MiningResult
    init: dict[str, str]
    goal: dict[str, str]
    problem: Problem
    result: object  # gstl.planning.loop.PlanResult
    demonstrated: list[tuple[str, ...]]
    seconds: dict[str, float] = field(default_factory=dict)
    overlay: Path | None = None
    #: the planner's move durations (mined theories state none; written to durations.lp)
    durations: dict[str, tuple] = field(default_factory=dict)
    agents: dict[str, str] = field(default_factory=dict)  # agent instance → type, in the scene
    boxes: list[str] = field(default_factory=list)  # box/8 facts of the initial scene

    @property
    def legend(self) -> dict[str, str]:
        return self.mining.legend


def demonstrated_orders(mining) -> list[tuple[str, ...]]:
    """The action sequence each demonstration performed, in the mined theory's names."""
    from gstl.mining.generalise import replay

    orders = []
    for demo in mining.demos:
        order = tuple(s.action for s in replay(mining, demo) if s.occurrence is not None
                      and s.action is not None)
        orders.append(order)
    return orders


def run_demo(dataset: Dataset | None = None, *, deadline: float = 40, move_seconds: float = 5,
             jobs: int = 2, scheduler: str | None = None, overlay: Path | None = None,
             progress: Progress | None = None) -> DemoRun:
    """Run every stage; ``progress`` receives one line per stage."""
    from dataclasses import replace

    from gstl.mining.generalise import mine
    from gstl.mining.placement import scene_box_facts
    from gstl.mining.scene import common_goal, scene_agents, scene_terms, term_signals
    from gstl.planning.loop import Planner

    say = progress or (lambda _line: None)
    data = dataset or bundled()
    ontology: Ontology = read_ontology(data.ontology)
    seconds: dict[str, float] = {}

    started = time.perf_counter()
    recordings = [*data.demos, data.scene]
    say(f"[1/4] preprocess: {len(recordings)} RGB-D videos → frame tables "
        f"(HSV filter, kernel and median filters, depth masks; {jobs} job(s))")
    tables = preprocess_all(recordings, data.profile, jobs=jobs, scheduler=scheduler,
                            overlay=overlay)
    *demo_tables, scene_table = tables
    seconds["preprocess"] = time.perf_counter() - started
    say(f"      {sum(t.n_frames for t in tables)} frames in {seconds['preprocess']:.1f} s")

    started = time.perf_counter()
    say(f"[2/4] mine: spatial terms → Always formulas → action primitives over "
        f"{len(demo_tables)} demonstrations")
    mining = mine(demo_tables, ontology, fps=[r.fps for r in data.demos],
                  names=[r.name for r in data.demos])
    if not mining.actions:
        raise GstlError("no action primitive found in the demonstrations",
                        file=data.demos[0].video.parent)
    demonstrated = demonstrated_orders(mining)
    seconds["mine"] = time.perf_counter() - started
    for action in mining.actions:
        paper = f" (paper's {action.paper})" if action.paper else ""
        say(f"      {action.name}{paper}: {action.key[1]} → {action.key[2]} "
            f"while {action.key[0]}, seen in {action.action.support} demo(s)")

    started = time.perf_counter()
    say(f"[3/4] scene: initial terms from {data.scene.video.name}; goal = terms that hold "
        "at the end of every demonstration")
    settings = mining.settings
    scene_signals = term_signals(scene_table, ontology, settings, data.scene.fps)
    init = scene_terms(scene_signals, scene_signals.first_frame, "init")
    agents = scene_agents(scene_table, ontology, settings)
    goal = common_goal([d.signals for d in mining.demos])
    if not goal:
        raise GstlError("the demonstrations end in no common scene: no goal to learn")
    say("      init: " + ", ".join(init))
    say("      agents: " + (", ".join(f"{i} ({t})" for i, t in sorted(agents.items()))
                           or "none seen in the scene"))
    say("      goal: " + ", ".join(goal))
    boxes = scene_box_facts(scene_table, scene_table.first_frame)
    theory = _with_scene_terms(mining.theory, {**init, **goal})
    theory = replace(theory, extra=tuple(theory.extra) + tuple(boxes))
    problem = Problem(frozenset(init), frozenset(goal), _number(deadline), "demo")
    seconds["scene"] = time.perf_counter() - started

    started = time.perf_counter()
    say(f"[4/4] plan: proposer (clingo) ⇄ verifier (pySMT, PySAT), "
        f"ψ = <>_[0,{deadline:g}] (goal), {move_seconds:g} s per move")
    durations = {name: (_number(move_seconds),) * 2 for name in theory.actions}
    planner = Planner(theory, problem, durations=durations, all_candidates=True)
    result = planner.plan()  # ties broken by the planner's rule, from demonstrated/3 facts
    seconds["plan"] = time.perf_counter() - started
    seconds["total"] = sum(seconds.values())
    return DemoRun(data, demo_tables, scene_table, mining, init, goal, problem, result,
                   demonstrated, seconds, overlay, durations, agents, boxes)


def _number(value: float) -> int | Fraction:
    frac = Fraction(str(value))
    return int(frac) if frac.denominator == 1 else frac


def _with_scene_terms(theory, terms: dict[str, str]):
    """Declare scene terms the theory lacks (a relation no action touches still holds)."""
    from dataclasses import replace

    merged = dict(theory.terms)
    for name, text in terms.items():
        merged.setdefault(name, text)
    return replace(theory, terms=dict(sorted(merged.items())))


# --------------------------------------------------------------------------- outputs


def plan_lines(run: DemoRun, folder: str | os.PathLike[str] | None = None) -> list[str]:
    """The timed plan, with the paper's names beside the mined ones; every order that tied and
    the rule that chose; the command that plans the written files again."""
    result = run.result
    if result.schedule is None:
        return [f"{result.status.replace('_', ' ')}:", *(f"  - {r}" for r in result.reasons)]
    legend = run.legend
    lines = [f"timed plan (makespan {float(result.makespan):g} s, deadline "
             f"{float(run.problem.deadline):g} s, {result.candidates_tried} candidate(s) "
             "verified):"]
    for step in result.plan:
        name = step["action"]
        paper = f"  = paper's {legend[name]}" if name in legend else ""
        span = f"{float(step['start']):g}–{float(step['end']):g} s"
        lines.append(f"  {span:>10}  {name}{paper}")
    names = [legend.get(s["action"], s["action"]) for s in result.plan]
    lines.append("in the paper's names: " + ", ".join(names))
    if result.validation is not None:
        lines.append(f"re-checked: {result.validation.summary()}")
    if len(result.ties) > 1:
        from gstl.planning.loop import TIE_RULE

        lines.append(f"{len(result.ties)} orders tie at makespan {float(result.makespan):g} s:")
        for steps in result.ties:
            names = ", ".join(f"{a} ({legend[a]})" if a in legend else a
                              for step in steps for a in step)
            lines.append(f"  {names}")
        lines.append(f"rule: {TIE_RULE}")
        lines.append(f"chosen: {result.tie_choice}")
    if folder is not None:
        out = Path(folder)
        lines.append("the same plan from the written files: gstl plan "
                     f"{out / 'domain.lp'} {out / 'problem.lp'} --durations "
                     f"{out / 'durations.lp'} --all")
    return lines


def to_json(run: DemoRun, outputs: dict[str, str] | None = None) -> dict:
    out = run.result.to_json()
    out["legend"] = run.legend
    out["init"] = sorted(run.init)
    out["goal"] = sorted(run.goal)
    out["demonstrated_orders"] = [list(o) for o in run.demonstrated]
    out["stage_seconds"] = {k: round(v, 3) for k, v in run.seconds.items()}
    if outputs:
        out["outputs"] = outputs
    return out


def write_outputs(run: DemoRun, folder: str | os.PathLike[str]) -> dict[str, str]:
    """Mined theory (.lp, .gstl), problem, plan JSON, Gantt chart, mined-intervals timeline,
    durations the plan used, frame tables and the overlay video; each written whole or not at
    all."""
    from gstl.mining.report import gstl_text, header
    from gstl.mining.scene import scene_facts
    from gstl.mining.timeline import plot_timeline

    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    written: dict[str, str] = {}

    def text(name: str, content: str) -> None:
        with atomic_output(out / name) as handle:
            handle.write(content)
        written[name] = str(out / name)

    text("domain.lp", theory_to_facts(run.mining.theory, header(run.mining)))
    text("domain.gstl", gstl_text(run.mining))
    text("problem.lp", scene_facts(run.init, "init", f"initial scene: first frame of "
                                   f"{run.dataset.scene.video.name}", agents=run.agents)
         + scene_facts(run.goal, "goal", "goal: the terms that hold at the end of every "
                       "demonstration", deadline=float(run.problem.deadline))
         + "% the initial scene's boxes (metres), for the metric check\n"
         + "".join(f"{b}\n" for b in run.boxes))
    text("durations.lp", durations_facts(run.durations))
    text("plan.json", json.dumps(to_json(run), indent=2, ensure_ascii=False) + "\n")
    frames = out / "frames"
    frames.mkdir(exist_ok=True)
    for recording, table in zip([*run.dataset.demos, run.dataset.scene],
                                [*run.tables, run.scene_table], strict=True):
        write_frame_table(table, frames / f"{recording.name}.csv")
    written["frames"] = str(frames)
    plot_timeline(run.mining, out / "timeline.png")
    written["timeline.png"] = str(out / "timeline.png")
    if run.result.schedule is not None:
        from gstl.planning.gantt import draw_gantt

        names = [run.legend.get(s["action"], s["action"]) for s in run.result.plan]
        draw_gantt(run.result.schedule, out / "gantt.png", title=", ".join(names),
                   goal=run.problem.goal)
        written["gantt.png"] = str(out / "gantt.png")
    if run.overlay is not None and run.overlay.exists():
        target = out / f"overlay_{run.dataset.demos[0].name}.webm"
        from gstl.video.overlay import annotate_video

        annotate_video(run.overlay, target, overlay_captions(run.mining, 0))
        run.overlay.unlink()
        written[target.name] = str(target)
    return written


def overlay_captions(mining, index: int):
    """Frame → what the overlay says of demonstration ``index``: the kept action whose hand
    run covers the frame (with the paper's name) and the terms that hold, as mined (the terms
    the theory uses and the hand terms, without ``*_empty``)."""
    from gstl.video.overlay import Caption

    demo = mining.demos[index]
    legend = mining.legend
    wanted = set(mining.theory.terms)
    runs = [r for r in demo.runs if (r.term.name in wanted or r.term.kind == "hand")
            and not r.term.name.endswith("_empty")]
    bands = []
    for occ in demo.occurrences:
        name = mining.action_of(occ) or "an unkept action"
        label = f"{name} = paper's {legend[name]}" if name in legend else name
        bands.append((occ.frames["t3"], occ.frames["t4"], f"{label} by {occ.agent}"))

    def caption(frame: int) -> Caption:
        actions = [label for lo, hi, label in bands if lo <= frame <= hi]
        terms = sorted({r.term.name for r in runs if r.first <= frame <= r.last},
                       key=lambda t: (not t.startswith("hand"), t))
        return Caption("; ".join(actions) or None, tuple(terms), "holds (*_empty not shown)")

    return caption


def durations_facts(durations: dict[str, tuple]) -> str:
    """The move durations the demo planned with, as a ``--durations`` file for ``gstl plan``."""
    lines = ["% move durations the demo planned with (seconds): gstl plan domain.lp problem.lp "
             "--durations durations.lp"]
    for name, (lo, hi) in sorted(durations.items()):
        lines.append(f"duration({name}, {_fact_number(lo)}, {_fact_number(hi)}).")
    return "\n".join(lines) + "\n"


def _fact_number(value) -> str:
    return str(value) if isinstance(value, int) else f'"{value}"'


def temporary_overlay(suffix: str = ".avi") -> Path:
    """A fresh path for the overlay video until the outputs are written (MJPG: fast, and the
    demo re-encodes it with the mined captions)."""
    handle, name = tempfile.mkstemp(prefix="gstl-overlay-", suffix=suffix)
    os.close(handle)
    os.unlink(name)
    return Path(name)
