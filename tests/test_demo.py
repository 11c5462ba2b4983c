"""The main job: ``gstl demo`` on the bundled data tells the paper's whole story."""

from __future__ import annotations

import json

from gstl.cli import main


def test_demo_plans_the_papers_order_from_pixels(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["-q", "demo", "--out", str(out), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["status"] == "feasible"
    names = [report["legend"].get(step["action"]) for step in report["plan"]]
    assert names == ["a3", "a2", "a1"]
    assert report["makespan"] == 38
    assert all({"action", "start", "end"} <= set(step) for step in report["plan"])
    assert report["candidates_tried"] >= 1
    # the learned goal is the paper's s*1, s*2, s*3 (and their converses)
    assert {"cup_top_plate", "fork_left_plate", "spoon_right_plate"} <= set(report["goal"])
    assert {"cup_back_plate", "fork_left_cup", "spoon_left_fork"} <= set(report["init"])
    assert set(report["legend"].values()) == {"a1", "a2", "a3", "a4"}
    for name in ("domain.lp", "domain.gstl", "problem.lp", "plan.json", "gantt.png",
                 "timeline.png", "overlay_demo1.mp4", "frames/unset.csv"):
        assert (out / name).stat().st_size > 0, name
    # the written theory and problem are ordinary fact files: gstl plan reads them again, with
    # the learned overlap bounds (fractions of a second) on a step of one frame (15 fps)
    capsys.readouterr()
    assert main(["plan", str(out / "domain.lp"), str(out / "problem.lp"), "--json",
                 "--time-step", "1/15"]) == 0
    assert json.loads(capsys.readouterr().out)["status"] == "feasible"


def test_demo_reports_an_impossible_deadline(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--deadline", "-1"]) == 2
    assert "must be positive" in capsys.readouterr().err
