"""``gstl propose``: output, exit codes, and one-line errors for bad input."""

from __future__ import annotations

import json

from gstl.cli import main


def propose(*args):
    return main(["propose", *map(str, args)])


def test_all_candidates(table_setting, capsys):
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp", "--all") == 0
    out = capsys.readouterr().out
    assert "minimal horizon 3 (4 plans)" in out
    assert "a3 ; a2 ; a1" in out and "a1 ; a4 ; a3" in out


def test_json_and_graph(table_setting, tmp_path, capsys):
    png = tmp_path / "graph.png"
    assert propose(table_setting / "two_hands.lp", table_setting / "problem.lp", "--all",
                   "--json", "--plot-graph", png) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["horizon"] == 2 and len(data["candidates"]) == 8
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert not list(tmp_path.glob(".*part*"))


def test_no_plan_exits_1_with_reasons(table_setting, tmp_path, capsys):
    png = tmp_path / "none.png"
    code = propose(table_setting / "domain.lp", table_setting / "problem.lp",
                   "--max-horizon", "2", "--plot-graph", png)
    assert code == 1
    err = capsys.readouterr().err
    assert "no plan" in err and "s1star" in err
    assert png.exists()       # the graph still shows why


def test_goal_never_appears(tmp_path, capsys):
    (tmp_path / "d.lp").write_text("term(a). term(b). term(c). action(go). pre(go, a). "
                                   "add(go, b).\n")
    (tmp_path / "p.lp").write_text("init(a). goal(b). goal(c).\n")
    assert propose(tmp_path / "d.lp", tmp_path / "p.lp") == 1
    assert "goal c never appears" in capsys.readouterr().err


def test_domain_rule_file(table_setting, capsys):
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp", "--all",
                   "--encoding", table_setting / "plate_first.lp") == 0
    out = capsys.readouterr().out
    assert "(1 plan)" in out and "a3 ; a2 ; a1" in out


def _bad(tmp_path, capsys, domain: str, problem: str = "init(a). goal(b).\n") -> str:
    (tmp_path / "d.lp").write_text(domain)
    (tmp_path / "p.lp").write_text(problem)
    assert propose(tmp_path / "d.lp", tmp_path / "p.lp") == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    return err


def test_undeclared_term(tmp_path, capsys):
    err = _bad(tmp_path, capsys, "term(a). term(b). action(go). pre(go, a). add(go, zz).\n")
    assert "undeclared term zz" in err


def test_undeclared_action(tmp_path, capsys):
    err = _bad(tmp_path, capsys, "term(a). term(b). pre(go, a).\n")
    assert "undeclared action go" in err


def test_action_without_effects(tmp_path, capsys):
    err = _bad(tmp_path, capsys, "term(a). term(b). action(go).\n")
    assert "no preconditions and no effects" in err


def test_empty_goal(tmp_path, capsys):
    err = _bad(tmp_path, capsys, "term(a). term(b). action(go). add(go, b).\n", "init(a).\n")
    assert "empty goal" in err


def test_syntax_error_names_file_and_line(tmp_path, capsys):
    err = _bad(tmp_path, capsys, "term(a). term(b).\naction(go) add(go, b).\n")
    assert "d.lp" in err and "line 2" in err


def test_script_refused(table_setting, tmp_path, capsys):
    domain = tmp_path / "d.lp"
    domain.write_text((table_setting / "domain.lp").read_text()
                      + '\n#script (python)\nx = 1\n#end.\n')
    assert propose(domain, table_setting / "problem.lp") == 2
    assert "#script" in capsys.readouterr().err


def test_outside_include_refused_even_trusted(table_setting, tmp_path, capsys):
    folder = tmp_path / "mine"
    folder.mkdir()
    domain = folder / "d.lp"
    domain.write_text(f'#include "{table_setting / "domain.lp"}".\n')
    assert propose(domain, table_setting / "problem.lp") == 2
    assert "--trust" in capsys.readouterr().err
    assert propose(domain, table_setting / "problem.lp", "--trust") == 2
    assert "reaches outside" in capsys.readouterr().err
    (folder / "copy.lp").write_text((table_setting / "domain.lp").read_text())
    domain.write_text('#include "copy.lp".\n')
    assert propose(domain, table_setting / "problem.lp", "--trust") == 0


def test_bad_max_horizon_and_graph_suffix(table_setting, tmp_path, capsys):
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp",
                   "--max-horizon", "-1") == 2
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp",
                   "--plot-graph", tmp_path / "g.nosuchformat") == 2
    assert "cannot write" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_missing_encoding_file(table_setting, tmp_path, capsys):
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp",
                   "--encoding", tmp_path / "nope.lp") == 2
    assert "nope.lp" in capsys.readouterr().err
