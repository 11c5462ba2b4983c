"""gstl watch: recorded executions of the demo's plan, each with its ground truth.

The demo (run once per session) writes the mined theory, the problem, the plan (a3, a2, a1:
spoon, fork, cup) and the preprocessed recordings. demo1 carries the plan out; demo4 does the
other approach (cup, plate, spoon), so against the plan its cup move is unplanned and its plate
move is unplanned and makes the planned fork move unnecessary.

The other executions are rendered by ``gstl synth`` from scripts of their own (other layouts,
speeds, 320x240 at 10 fps) and preprocessed by ``gstl preprocess``; the frame tables and the
synth sidecars (fps, script, key frames) are in tests/data/watch, with the script that makes
them (``python tests/data/watch/make_scenarios.py``). Each is watched with and without
``--replan``; the events and the exit code are the ground truth the scripts were written for.
"""

from __future__ import annotations

import contextlib
import io
import json
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.frames import FrameTable, read_frame_table, write_frame_table
from gstl.theory import load, load_durations
from gstl.watch import ActionFormulas, Debounce

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data" / "table_setting"
SCENARIOS = ROOT / "tests" / "data" / "watch"


def gstl(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "gstl.cli", *args], capture_output=True,
                          text=True, input=stdin, cwd=ROOT, timeout=600)


@pytest.fixture(scope="module")
def demo(demo_run) -> Path:
    """The files of the session's one ``gstl demo`` run (tests/conftest.py)."""
    code, _, out = demo_run
    assert code == 0
    return out


@pytest.fixture(scope="module")
def fast() -> Path:
    """2 s moves: replanning after a late deviation fits the time left."""
    return SCENARIOS / "fast_moves.lp"


def watch_events(demo: Path, frames: Path, *extra: str) -> list[dict]:
    run = watch(demo, frames, "--json", *extra)
    return [json.loads(line) for line in run.stdout.splitlines()]


def watch(demo: Path, frames: Path | str, *extra: str, stdin: str | None = None):
    return gstl("watch", str(demo / "domain.lp"), str(demo / "problem.lp"),
                str(demo / "plan.json"), str(frames), "--fps", "15", "--durations",
                str(demo / "durations.lp"), *extra, stdin=stdin)


def scenario(demo: Path, name: str, *extra: str, durations: Path | None = None
             ) -> tuple[int, list[dict]]:
    """``gstl watch --json`` on a rendered execution (fps from its sidecar), in process:
    the exit code and the events."""
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        code = main(["watch", str(demo / "domain.lp"), str(demo / "problem.lp"),
                     str(demo / "plan.json"), str(SCENARIOS / f"{name}.csv"), "--json",
                     "--durations", str(durations or demo / "durations.lp"), *extra])
    return code, [json.loads(line) for line in buffer.getvalue().splitlines()]


def kinds(events: list[dict]) -> list[tuple]:
    return [(e["event"], e.get("kind"), e["action"]) for e in events]


def steps(events: list[dict]) -> list[tuple]:
    """What happened to actions and the goal (warnings and replans aside)."""
    return [k for k in kinds(events) if k[0] in ("started", "done", "deviation", "goal_reached",
                                                  "deadline_missed")]


S, D, G = "started", "done", "goal_reached"
SPOON, FORK, CUP, PLATE = "move_spoon_1", "move_fork_1", "move_cup_1", "move_plate_1"
AS_PLANNED = [(S, None, SPOON), (D, None, SPOON), (S, None, FORK), (D, None, FORK),
              (S, None, CUP), (D, None, CUP)]


def test_demo1_follows_the_plan(demo: Path) -> None:
    run = watch(demo, demo / "frames" / "demo1.csv", "--json")
    assert run.returncode == 0, run.stderr
    events = [json.loads(line) for line in run.stdout.splitlines()]
    assert kinds(events) == [
        ("started", None, "move_spoon_1"), ("done", None, "move_spoon_1"),
        ("started", None, "move_fork_1"), ("done", None, "move_fork_1"),
        ("started", None, "move_cup_1"), ("done", None, "move_cup_1"),
        ("goal_reached", None, None)]
    assert [e["frame"] for e in events] == sorted(e["frame"] for e in events)
    assert all(set(e) >= {"event", "frame", "time", "action"} for e in events)
    # --replan changes nothing when nothing deviates
    again = watch(demo, demo / "frames" / "demo1.csv", "--json", "--replan")
    assert again.returncode == 0 and again.stdout == run.stdout


def test_demo1_rendered_video_through_preprocess(demo: Path) -> None:
    run = gstl("watch", str(demo / "domain.lp"), str(demo / "problem.lp"),
               str(demo / "plan.json"), str(DATA / "demo1.mp4"), "--profile",
               str(DATA / "profile.json"), "--json")
    assert run.returncode == 0, run.stderr
    events = [json.loads(line) for line in run.stdout.splitlines()]
    assert [e["event"] for e in events][-1] == "goal_reached"
    assert [e["action"] for e in events if e["event"] == "done"] == [
        "move_spoon_1", "move_fork_1", "move_cup_1"]
    assert not [e for e in events if e["event"] == "deviation"]


def test_demo4_deviates_and_replans_to_the_goal(demo: Path) -> None:
    frames = demo / "frames" / "demo4.csv"
    plain = watch_events(demo, frames)
    unplanned = [e for e in plain if e.get("kind") == "unplanned_action"]
    assert [e["action"] for e in unplanned] == ["move_cup_1", "move_plate_1"]
    # the plate move makes the planned fork move unnecessary: its effects already hold
    assert "planned move_fork_1 already hold" in unplanned[1]["reason"]
    assert {"fork_left_plate", "plate_right_fork"} <= set(unplanned[1]["terms"])
    assert plain[-1]["event"] == "goal_reached"
    replanned = watch(demo, frames, "--json", "--replan")
    assert replanned.returncode == 0, replanned.stderr
    events = [json.loads(line) for line in replanned.stdout.splitlines()]
    plans = [e for e in events if e["event"] == "replanned" and e["plan"]]
    assert plans, events
    # the last new plan is carried out step by step to the goal
    last = plans[-1]
    after = [e for e in events if e["frame"] >= last["frame"]]
    assert [e["action"] for e in after if e["event"] == "done"] == [
        s["action"] for s in last["plan"]]
    assert events[-1]["event"] == "goal_reached"
    assert not [e for e in after if e["event"] == "deviation"]


# --------------------------------------------------------------------------- rendered executions


def moves(name: str) -> list[dict]:
    """The rendered execution's moves with their key frames (the synth sidecar)."""
    return json.loads((SCENARIOS / f"{name}.json").read_text())["moves"]


def test_rendered_follows_the_plan(demo: Path) -> None:
    code, events = scenario(demo, "follows")
    assert code == 0
    assert kinds(events) == AS_PLANNED + [(G, None, None)]
    # each action starts within its move (the hand reaches the object) and is done by its end
    for move, action in zip(moves("follows"), (SPOON, FORK, CUP), strict=True):
        started = next(e for e in events if e["event"] == S and e["action"] == action)
        done = next(e for e in events if e["event"] == D and e["action"] == action)
        assert move["start"] <= started["frame"] <= move["grip_end"]
        assert move["lift_end"] <= done["frame"] <= move["back_end"]
    assert scenario(demo, "follows", "--replan") == (code, events)


def test_rendered_fork_put_back_breaks_a_goal(demo: Path, fast: Path) -> None:
    code, events = scenario(demo, "fork_back")
    assert code == 1  # nothing puts the fork on the plate again
    assert steps(events) == AS_PLANNED[:4] + [("deviation", "term_broken", None)] * 2 \
        + AS_PLANNED[4:]
    broken = [e for e in events if e.get("kind") == "term_broken"]
    assert sorted(t for e in broken for t in e["terms"]) == ["fork_left_plate", "plate_right_fork"]
    back = moves("fork_back")[2]  # the third move puts the fork back
    assert back["start"] <= broken[0]["frame"] <= back["back_end"]
    # --replan with the demo's 5 s moves: fork and cup again do not fit the time left
    code, events = scenario(demo, "fork_back", "--replan")
    new = [e for e in events if e["event"] == "replanned"]
    assert code == 1 and new and new[0]["plan"] == [] and "infeasible" in new[0]["reason"]
    assert new[0]["frame"] > broken[0]["frame"]  # once the fork is at rest again
    # 2 s moves fit: the new plan moves the fork again, then the cup; the person moves only the
    # cup, which is then not the next step
    code, events = scenario(demo, "fork_back", "--replan", durations=fast)
    new = [e for e in events if e["event"] == "replanned"]
    assert code == 1 and [s["action"] for s in new[0]["plan"]] == [FORK, CUP]
    assert all(s["start"] >= new[0]["time"] for s in new[0]["plan"])
    after = [k for k in steps(events) if k[0] != "deviation" or k[1] == "unplanned_action"]
    assert ("deviation", "unplanned_action", CUP) in after


def test_rendered_fork_put_back_and_moved_again(demo: Path, fast: Path) -> None:
    code, events = scenario(demo, "fork_back_redo")
    assert code == 0  # the person repairs it: an unplanned move, and the goal holds in time
    assert steps(events) == AS_PLANNED[:4] + [("deviation", "term_broken", None)] * 2 + [
        ("deviation", "unplanned_action", FORK)] + AS_PLANNED[4:] + [(G, None, None)]
    # with --replan (2 s moves) the new plan is the fork, then the cup, carried out as planned
    code, events = scenario(demo, "fork_back_redo", "--replan", durations=fast)
    assert code == 0
    new = next(e for e in events if e["event"] == "replanned")
    assert [s["action"] for s in new["plan"]] == [FORK, CUP]
    assert [(e["event"], e["action"]) for e in events if e["frame"] > new["frame"]] == [
        (S, FORK), (D, FORK), (S, CUP), (D, CUP), (G, None)]


def test_rendered_slow_action_misses_the_deadline(demo: Path) -> None:
    for extra in ((), ("--replan",)):
        code, events = scenario(demo, "slow_cup", *extra)
        assert code == 1
        order = steps(events)
        assert order == AS_PLANNED[:5] + [("deviation", "effect_late", CUP),
                                          ("deviation", "deadline_unreachable", None),
                                          ("deadline_missed", None, None), (D, None, CUP),
                                          (G, None, None)]
        late = next(e for e in events if e.get("kind") == "effect_late")
        assert set(late["terms"]) == {"cup_top_plate", "plate_below_cup"}
        carry = moves("slow_cup")[2]  # the slow move: still carrying when it is late
        assert carry["lift_end"] <= late["frame"] <= carry["carry_end"]
        # the hand holds the cup until after the deadline: never at rest to replan
        assert not [e for e in events if e["event"] == "replanned"]


def test_rendered_unplanned_action_makes_a_step_unnecessary(demo: Path) -> None:
    code, events = scenario(demo, "unplanned")
    assert code == 0
    unplanned = [e for e in events if e.get("kind") == "unplanned_action"]
    assert [e["action"] for e in unplanned] == [CUP, PLATE]
    assert "planned later, now done early" in unplanned[0]["reason"]
    assert "the effects of planned move_fork_1 already hold" in unplanned[1]["reason"]
    assert [k for k in steps(events) if k[0] != "deviation"] == [
        (S, None, SPOON), (D, None, SPOON), (G, None, None)]
    # with --replan: a new plan from the scene after the cup move (plate, spoon), followed
    code, events = scenario(demo, "unplanned", "--replan")
    assert code == 0
    new = next(e for e in events if e["event"] == "replanned")
    assert [s["action"] for s in new["plan"]] == [PLATE, SPOON]
    assert [(e["event"], e["action"]) for e in events if e["frame"] > new["frame"]] == [
        (S, PLATE), (D, PLATE), (S, SPOON), (D, SPOON), (G, None)]


def test_rendered_drift_warns_before_anything_breaks(demo: Path) -> None:
    """The fork slid towards ε from the plate: its relation still holds (no deviation, the
    goal is reached) but the margin falls below the default warning margin (δ/4)."""
    code, events = scenario(demo, "fork_drift")
    assert code == 0
    warnings = [e for e in events if e["event"] == "warning"]
    assert sorted(t for e in warnings for t in e["terms"]) == [
        "fork_left_plate", "plate_right_fork"]
    assert all(e["kind"] == "low_margin" and 0 < e["margin"] < 0.0025 for e in warnings)
    slide = moves("fork_drift")[2]
    assert all(slide["start"] <= e["frame"] <= slide["back_end"] for e in warnings)
    assert steps(events) == AS_PLANNED + [(G, None, None)]
    # without warnings the same events; a plan followed without drift gives none
    code, quiet = scenario(demo, "fork_drift", "--warn-margin", "0")
    assert code == 0 and quiet == [e for e in events if e["event"] != "warning"]
    assert not [e for e in scenario(demo, "follows")[1] if e["event"] == "warning"]


def test_start_tolerates_the_miners_gap(demo: Path) -> None:
    """``start`` holds when the hand term begins at most max_gap frames after the precondition
    ended (sensing noise), not later; evaluated by the online monitor over states."""
    theory, _ = load(demo / "domain.lp", demo / "problem.lp")
    action = theory.actions[CUP]
    pre, hand = next(iter(action.pre)), action.hand_term
    terms = sorted(theory.terms)
    for gap in (0, 1, 3, 4):
        follow = ActionFormulas(theory, terms, max_gap=3)
        states = [{pre}] * 5 + [set()] * gap + [{hand}] * 6
        started = [t for t, state in enumerate(states)
                   if follow.started(CUP, follow.update(frozenset(state)))]
        assert started == ([5 + gap] if gap <= 3 else []), gap


def test_stdin_stream_equals_the_file(demo: Path) -> None:
    path = demo / "frames" / "demo1.csv"
    streamed = watch(demo, "-", "--json", stdin=path.read_text())
    assert streamed.returncode == 0, streamed.stderr
    assert streamed.stdout == watch(demo, path, "--json").stdout


@pytest.mark.parametrize("mutate, needle", [
    (lambda rows: rows[:3] + ["x,cup_1,cup,0,1,0,1,0,1"] + rows[3:], "line 4"),
    (lambda rows: ["frame,object,type"] + rows[1:], "missing column"),
    (lambda rows: rows[:6] + rows[11:], "expected frame 2, found 3"),  # frame 2 left out
    (lambda rows: rows[:2] + ["1,cup_1,cup,0,1,0,1,0,nan,1"] + rows[2:], "non-finite"),
    (lambda rows: rows[:2] + ["1,bot_1,robot,0,1,0,1,0,1,1"] + rows[2:], "frame 1"),
    # beyond csv's field limit: a _csv.Error traceback before
    (lambda rows: rows[:2] + ["1," + "x" * 140000 + ",cup,0,1,0,1,0,1,1"] + rows[2:],
     "line 3: not CSV: field larger than field limit"),
])
def test_bad_stdin_exits_2(demo: Path, mutate, needle: str) -> None:
    rows = (demo / "frames" / "demo1.csv").read_text().splitlines()
    run = watch(demo, "-", stdin="\n".join(mutate(rows[:40])) + "\n")
    assert run.returncode == 2
    assert needle in run.stderr and len(run.stderr.strip().splitlines()) == 1
    assert "Traceback" not in run.stderr


def test_bad_plan_and_fps_exit_2(demo: Path, tmp_path: Path) -> None:
    bad = tmp_path / "plan.json"
    bad.write_text(json.dumps({"status": "feasible", "plan": [{"action": "fly", "start": 1,
                                                               "end": 2, "step": 1}]}))
    run = gstl("watch", str(demo / "domain.lp"), str(demo / "problem.lp"), str(bad),
               str(demo / "frames" / "demo1.csv"), "--fps", "15")
    assert run.returncode == 2 and "unknown action 'fly'" in run.stderr
    bad.write_text("{")
    run = gstl("watch", str(demo / "domain.lp"), str(demo / "problem.lp"), str(bad),
               str(demo / "frames" / "demo1.csv"), "--fps", "15")
    assert run.returncode == 2 and "not JSON" in run.stderr
    run = gstl("watch", str(demo / "domain.lp"), str(demo / "problem.lp"),
               str(demo / "plan.json"), str(demo / "frames" / "demo1.csv"))
    assert run.returncode == 2 and "--fps" in run.stderr
    run = watch(demo, DATA / "demo1.mp4")
    assert run.returncode == 2 and "needs --profile" in run.stderr
    run = watch(demo, "-", "--profile", str(DATA / "profile.json"), stdin="")
    assert run.returncode == 2 and "needs a video" in run.stderr


def test_python_api(demo: Path) -> None:
    import gstl

    theory, problem = load(demo / "domain.lp", demo / "problem.lp")
    plan = json.loads((demo / "plan.json").read_text())
    table = read_frame_table(demo / "frames" / "demo4.csv")
    watcher = gstl.Watcher(theory, problem, plan, fps=15, replan=True,
                           durations=load_durations(demo / "durations.lp"))
    events = [e for t in range(table.n_frames) for e in watcher.update(table.slice(t, t + 1))]
    assert watcher.succeeded and events[-1].event == "goal_reached"
    assert any(e.event == "replanned" for e in events)
    assert all(s in ("done", "waiting") for _, s in watcher.states())
    # the observed scene at the end is the goal's
    assert problem.goal <= watcher.observed_problem(events[-1].time).init


def test_python_api_takes_a_plan_result_and_needs_fps(demo: Path) -> None:
    import gstl

    theory, problem = load(demo / "domain.lp", demo / "problem.lp")
    durations = load_durations(demo / "durations.lp")
    # every candidate verified: the tie rule picks the order demo1 performed
    result = gstl.Planner(theory, problem, durations=durations, all_candidates=True).plan()
    table = read_frame_table(demo / "frames" / "demo1.csv")
    watcher = gstl.Watcher(theory, problem, result, fps=15)
    events = watcher.update(table)  # a whole table at once is the same as frame by frame
    assert [e.event for e in events][-1] == "goal_reached" and watcher.succeeded
    assert [e.action for e in events if e.event == "done"] == [a["action"] for a in result.plan]
    with pytest.raises(GstlError, match="no fps"):
        gstl.Watcher(theory, problem, result).update(table)


def debounced(raw: list[bool], min_run: int) -> list[tuple[int, bool]]:
    """Reference: scanning forward, a value different from the current one that lasts
    ``min_run`` frames from t on becomes the current one at t."""
    state, out, t = raw[0], [], 1
    while t < len(raw):
        run = raw[t:t + min_run]
        if raw[t] != state and len(run) == min_run and all(v == raw[t] for v in run):
            state = raw[t]
            out.append((t, state))
        t += 1
    return out


@settings(max_examples=300, deadline=None)
@given(st.lists(st.booleans(), min_size=1, max_size=60), st.integers(1, 6))
@example([False, True], 1)  # the filter off: every change counts at once
def test_debounce_equals_the_offline_reference(raw: list[bool], min_run: int) -> None:
    online = Debounce(min_run)
    changes = []
    for t, value in enumerate(raw):
        for onset, term, holds in online.update(t, frozenset({"s"} if value else ())):
            assert term == "s" and t == onset + min_run - 1  # decided min_run - 1 frames late
            changes.append((onset, holds))
    assert changes == debounced(raw, min_run)


def test_hand_start_and_precondition_break_in_one_frame(demo: Path, tmp_path: Path) -> None:
    """The cup, and the hand on it, jump to the cup's place in the very frame the hand reaches
    it: the start and the precondition's end are decided in the same update, and the start must
    come first (the running action deletes the precondition; nobody else broke it)."""
    table = read_frame_table(demo / "frames" / "demo1.csv")
    events = watch_events(demo, demo / "frames" / "demo1.csv")
    c0 = next(e["frame"] for e in events if e["event"] == "started"
              and e["action"] == "move_cup_1") - table.first_frame
    cup, hand = table.objects.index("cup_1"), table.objects.index("hand_1")
    boxes = table.boxes.copy()
    boxes[c0:, cup] = table.boxes[-1, cup]
    shift = table.boxes[-1, cup] - table.boxes[c0, cup]
    boxes[c0:c0 + 30, hand] = table.boxes[c0, hand] + shift
    path = tmp_path / "jump.csv"
    write_frame_table(FrameTable(table.first_frame, table.objects, table.types, boxes), path)
    got = watch_events(demo, path)
    assert not [e for e in got if e["event"] == "deviation"], got
    assert ("started", "move_cup_1") in [(e["event"], e["action"]) for e in got]
    assert got[-1]["event"] == "goal_reached"


def test_finish_estimate_follows_the_schedule(demo: Path) -> None:
    """Nothing started: the plan's makespan (38 from origin 1: 37 s of watch time), shifted by
    how late (or early) the first step is against the schedule."""
    theory, problem = load(demo / "domain.lp", demo / "problem.lp")
    plan = json.loads((demo / "plan.json").read_text())
    import gstl

    watcher = gstl.Watcher(theory, problem, plan, fps=15)
    first = min(step["start"] for step in plan["plan"]) - plan["origin"]
    span = plan["makespan"] - plan["origin"]
    for now in (0.0, first, first + 4.5):
        assert watcher.finish_estimate(now) == pytest.approx(span + now - first)
    assert watcher.deadline == plan["deadline"] - plan["origin"]
