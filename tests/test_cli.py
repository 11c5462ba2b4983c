"""The CLI as a user meets it: help with examples everywhere, verbosity flags, exit codes."""

from __future__ import annotations

import pytest

from gstl.cli import build_parser, main

COMMANDS = sorted(build_parser()._subparsers._group_actions[0].choices)  # noqa: SLF001


def test_every_command_is_there():
    assert {"check", "demo", "export-pddl", "import-pddl", "mine", "plan", "preprocess",
            "propose", "scene", "synth"} <= set(COMMANDS)


@pytest.mark.parametrize("command", COMMANDS)
def test_help_has_an_example(command, capsys):
    with pytest.raises(SystemExit) as info:
        main([command, "--help"])
    assert info.value.code == 0
    out = capsys.readouterr().out
    assert "Example" in out and f"gstl {command}" in out


def test_no_command_prints_help_and_exits_2(capsys):
    assert main([]) == 2
    assert "COMMAND" in capsys.readouterr().out


def test_usage_errors_are_one_line_exit_2(capsys):
    with pytest.raises(SystemExit) as info:
        main(["plan"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "error:" in err


def test_quiet_and_verbose_are_exclusive(capsys):
    with pytest.raises(SystemExit) as info:
        main(["-q", "-v", "plan", "a", "b"])
    assert info.value.code == 2


def test_missing_file_is_one_line_exit_2(tmp_path, capsys):
    assert main(["plan", str(tmp_path / "no.lp"), str(tmp_path / "no2.lp")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no.lp" in err and "Traceback" not in err


def test_no_plan_exits_1(tmp_path, capsys):
    domain = tmp_path / "d.lp"
    domain.write_text("term(a). term(b). action(x). pre(x, b). add(x, a).\n")
    problem = tmp_path / "p.lp"
    problem.write_text("init(a). goal(b).\n")
    assert main(["plan", str(domain), str(problem)]) == 1
    assert "b" in capsys.readouterr().out + capsys.readouterr().err
