"""gstl watch: recorded executions of the demo's plan, each with its ground truth.

The demo (run once, module-scoped) writes the mined theory, the problem, the plan (a3, a2, a1:
spoon, fork, cup) and the preprocessed recordings. demo1 carries the plan out; demo4 does the
other approach (cup, plate, spoon), so against the plan its cup move is unplanned and its plate
move is unplanned and makes the planned fork move unnecessary. Two more executions are built
from demo1's table: the fork put back beside the cup after it reached the plate (frames of
its move played backwards, by someone else), and the cup move played eight times slower.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from gstl.errors import GstlError
from gstl.frames import FrameTable, read_frame_table, write_frame_table
from gstl.theory import load, load_durations
from gstl.watch import Debounce

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data" / "table_setting"


def gstl(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "gstl.cli", *args], capture_output=True,
                          text=True, input=stdin, cwd=ROOT, timeout=600)


@pytest.fixture(scope="module")
def demo(demo_run) -> Path:
    """The files of the session's one ``gstl demo`` run (tests/conftest.py)."""
    code, _, out = demo_run
    assert code == 0
    return out


def frames_of(table: FrameTable, rows: np.ndarray) -> FrameTable:
    return FrameTable(table.first_frame, table.objects, table.types, table.boxes[rows],
                      table.source)


@pytest.fixture(scope="module")
def scenarios(demo: Path) -> dict[str, Path]:
    return build_scenarios(demo)


def build_scenarios(demo: Path) -> dict[str, Path]:
    """Executions built from demo1 (written beside the demo's files): the frames of each move
    found from the events of a watch run over demo1 itself."""
    table = read_frame_table(demo / "frames" / "demo1.csv")
    events = watch_events(demo, demo / "frames" / "demo1.csv")
    at = {(e["event"], e["action"]): e["frame"] - table.first_frame for e in events}
    n = table.n_frames
    fork = table.objects.index("fork_1")
    # someone puts the fork back: its own move's boxes backwards at double speed, just after the
    # fork move and before the cup move, without the hand (the hand stays where it is)
    f0, f1 = at[("started", "move_fork_1")], at[("done", "move_fork_1")]
    c0 = at[("started", "move_cup_1")]
    back = table.boxes.copy()
    path = table.boxes[f1 + 5:f0 - 6:-2, fork]
    begin = f1 + 10
    assert begin + len(path) < c0 - 10
    back[begin:begin + len(path), fork] = path
    back[begin + len(path):, fork] = table.boxes[f0 - 5, fork]
    # the cup move eight times slower: each of its frames eight times
    c1 = at[("done", "move_cup_1")] + 5
    slow = np.concatenate([np.arange(c0), np.repeat(np.arange(c0, c1), 8), np.arange(c1, n)])
    out = {}
    for name, boxes in (("fork_back", back), ("slow_cup", table.boxes[slow])):
        path = demo / f"{name}.csv"
        write_frame_table(FrameTable(table.first_frame, table.objects, table.types, boxes),
                          path)
        out[name] = path
    return out


def watch_events(demo: Path, frames: Path, *extra: str) -> list[dict]:
    run = watch(demo, frames, "--json", *extra)
    return [json.loads(line) for line in run.stdout.splitlines()]


def watch(demo: Path, frames: Path | str, *extra: str, stdin: str | None = None):
    return gstl("watch", str(demo / "domain.lp"), str(demo / "problem.lp"),
                str(demo / "plan.json"), str(frames), "--fps", "15", "--durations",
                str(demo / "durations.lp"), *extra, stdin=stdin)


def kinds(events: list[dict]) -> list[tuple]:
    return [(e["event"], e.get("kind"), e["action"]) for e in events]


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


def test_fork_put_back_breaks_a_goal(demo: Path, scenarios: dict[str, Path],
                                     tmp_path: Path) -> None:
    def run(*extra: str) -> list[dict]:
        done = watch(demo, scenarios["fork_back"], "--json", *extra)
        assert done.returncode == 1, done.stderr  # nothing puts the fork on the plate again
        events = [json.loads(line) for line in done.stdout.splitlines()]
        broken = [e for e in events if e.get("kind") == "term_broken"]
        assert {"fork_left_plate", "plate_right_fork"} <= {t for e in broken for t in e["terms"]}
        assert all(e["frame"] < events[-1]["frame"] or e["event"] != "goal_reached"
                   for e in events)
        assert "goal_reached" not in [e["event"] for e in events]
        return events

    plain = run()
    assert not [e for e in plain if e["event"] == "replanned"]
    # the demo's 5 s moves: fork and cup again take 25 s, more than the time left
    events = run("--replan")
    new = [e for e in events if e["event"] == "replanned"]
    assert new and new[0]["plan"] == [] and "infeasible" in new[0]["reason"]
    broken = min(e["frame"] for e in events if e.get("kind") == "term_broken")
    assert new[0]["frame"] > broken  # once the fork is at rest again
    # 2 s moves fit: the new plan moves the fork again (and the cup)
    fast = tmp_path / "fast.lp"
    fast.write_text("".join(f"duration({a}, 2, 2).\n" for a in (
        "move_cup_1", "move_fork_1", "move_plate_1", "move_spoon_1")))
    events = run("--replan", "--durations", str(fast))
    new = [e for e in events if e["event"] == "replanned"]
    assert new and "move_fork_1" in [s["action"] for s in new[0]["plan"]]
    assert all(s["start"] >= new[0]["time"] for s in new[0]["plan"])


def test_slow_action_misses_the_deadline(demo: Path, scenarios: dict[str, Path]) -> None:
    run = watch(demo, scenarios["slow_cup"], "--json")
    assert run.returncode == 1, run.stderr
    events = [json.loads(line) for line in run.stdout.splitlines()]
    order = [(e["event"], e.get("kind")) for e in events]
    assert ("deviation", "effect_late") in order
    assert ("deviation", "deadline_unreachable") in order
    assert ("deadline_missed", None) in order
    late = next(e for e in events if e.get("kind") == "effect_late")
    assert late["action"] == "move_cup_1" and "cup_top_plate" in late["terms"]
    assert order.index(("deviation", "effect_late")) < order.index(("deadline_missed", None))
    # goal reached after the deadline is still a failure
    text = watch(demo, scenarios["slow_cup"])
    assert text.returncode == 1 and "too late" in text.stdout.splitlines()[-1]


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
