"""One CLI: the same flags in every command, outputs that fail as one line, a quiet closed pipe.

Everything runs through :func:`gstl.cli.main` on real files; what only a process shows (a closed
pipe, a missing extra at import time) runs in a subprocess."""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from gstl.cli import build_parser, main
from gstl.errors import Outputs
from gstl.space.graph import DEFAULT_EPS, DEFAULT_TOL
from tests.helpers.paths import ROOT

PARSER = build_parser()
SUBPARSERS = PARSER._subparsers._group_actions[0].choices  # noqa: SLF001
TABLE = ROOT / "data" / "examples" / "table.csv"
DOMAIN = ROOT / "asp" / "table_setting" / "domain.lp"
PROBLEM = ROOT / "asp" / "table_setting" / "problem.lp"


def _options(parser: argparse.ArgumentParser):
    for action in parser._actions:  # noqa: SLF001
        if action.option_strings and action.help != argparse.SUPPRESS:
            yield action


@pytest.mark.parametrize("command", sorted(SUBPARSERS))
def test_every_option_has_help(command):
    missing = [a.option_strings[-1] for a in _options(SUBPARSERS[command])
               if not a.help or not a.help.strip()]
    missing += [a.dest for a in SUBPARSERS[command]._actions  # noqa: SLF001
                if not a.option_strings and not a.help]
    assert not missing, f"gstl {command}: no help for {missing}"


@pytest.mark.parametrize("command", sorted(SUBPARSERS))
def test_every_command_has_json_and_verbosity(command):
    flags = {s for a in _options(SUBPARSERS[command]) for s in a.option_strings}
    assert {"--json", "-v", "-q"} <= flags


@pytest.mark.parametrize("command", sorted(SUBPARSERS))
def test_one_naming_rule(command):
    """Outputs are -o/--output; pictures are --plot-<what>; no visible --out/--out-dir."""
    for action in _options(SUBPARSERS[command]):
        names = set(action.option_strings)
        assert not names & {"--out", "--out-dir", "--gantt", "--graph", "--overlay", "--plot"}
        if action.dest.startswith("plot"):
            assert all(n.startswith("--plot-") for n in names), names
        if action.dest == "output":
            assert names == {"-o", "--output"}


def test_eps_and_tol_have_one_default():
    seen = 0
    for parser in SUBPARSERS.values():
        for action in parser._actions:  # noqa: SLF001
            if action.dest == "eps":
                assert action.default == DEFAULT_EPS
                seen += 1
            if action.dest == "tol":
                assert action.default == DEFAULT_TOL
    assert seen >= 3  # check, mine, scene
    import inspect

    from gstl.api import spatial_signal

    defaults = inspect.signature(spatial_signal).parameters
    assert (defaults["eps"].default, defaults["tol"].default) == (DEFAULT_EPS, DEFAULT_TOL)


def test_readme_command_table_lists_every_command():
    readme = (ROOT / "README.md").read_text()
    rows = [line for line in readme.splitlines() if line.startswith("| `gstl ")]
    for command in SUBPARSERS:
        assert any(f"`gstl {command}" in row for row in rows), f"{command} not in README table"


def test_version_from_the_package_metadata(capsys):
    from importlib.metadata import version

    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"gstl {version('gstl')}"


@pytest.mark.parametrize("argv", [["-q", "check"], ["check", "-q"]])
def test_quiet_on_either_side(argv):
    args = PARSER.parse_args([*argv, "x", "--frames", "t.csv"])
    assert args.quiet and not args.verbose


@pytest.mark.parametrize("argv", [["-v", "plan", "d.lp"], ["plan", "d.lp", "-v"]])
def test_verbose_on_either_side(argv):
    assert PARSER.parse_args(argv).verbose


def _one_error_line(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "error:" in err and "Traceback" not in err, err
    return err


def _scene(out, *extra) -> list[str]:
    return ["scene", str(TABLE), "--frame", "0", "--as", "init", "-o", str(out), *extra]


def test_output_under_a_regular_file(tmp_path, capsys):
    (tmp_path / "f").write_text("x")
    assert main(_scene(tmp_path / "f" / "s.lp")) == 2
    assert "is a file" in _one_error_line(capsys)


def test_output_naming_a_folder(tmp_path, capsys):
    assert main(_scene(tmp_path)) == 2
    assert "folder" in _one_error_line(capsys)


def test_output_in_a_place_nobody_can_write(capsys):
    """/proc/self takes no new files, even for root (a chmod'ed folder would not stop root)."""
    assert main(_scene("/proc/self/gstl-scene.lp")) == 2
    _one_error_line(capsys)


def test_output_that_is_an_input_is_refused(tmp_path, capsys):
    table = tmp_path / "t.csv"
    table.write_bytes(TABLE.read_bytes())
    assert main(["scene", str(table), "--frame", "0", "--as", "init", "-o", str(table)]) == 2
    assert "input" in _one_error_line(capsys)
    assert table.read_bytes() == TABLE.read_bytes()


@pytest.mark.parametrize("argv", [
    ["mine", "{t}", "-o", "{t}"],
    ["mine", "{t}", "-o", "m.lp", "--plot-timeline", "{t}"],
    ["ground", "{d}", "-o", "{d}"],
    ["import-pddl", "{d}", "{t}", "-o", "{t}"],
    ["preprocess", "--boxes", "{t}", "--depth", "x", "--profile", "{d}", "-o", "{t}"],
])
def test_every_command_refuses_to_overwrite_an_input(tmp_path, capsys, argv):
    table, domain = tmp_path / "t.csv", tmp_path / "d.lp"
    table.write_bytes(TABLE.read_bytes())
    domain.write_bytes(DOMAIN.read_bytes())
    argv = [a.format(t=table, d=domain) for a in argv]
    assert main(argv) == 2
    assert "input" in _one_error_line(capsys)
    assert table.read_bytes() == TABLE.read_bytes() and domain.read_bytes() == DOMAIN.read_bytes()


def test_output_through_a_symlink_writes_the_target(tmp_path):
    target = tmp_path / "real.lp"
    target.write_text("old\n")
    link = tmp_path / "link.lp"
    link.symlink_to(target)
    assert main(_scene(link)) == 0
    assert link.is_symlink() and "init(" in target.read_text()


def test_output_into_dev_null_keeps_the_device():
    assert main(_scene("/dev/null")) == 0
    assert Path("/dev/null").is_char_device()


def test_output_into_dev_full_is_one_line(capsys):
    assert main(_scene("/dev/full")) == 2
    assert "/dev/full" in _one_error_line(capsys)
    assert Path("/dev/full").is_char_device()


def test_output_into_a_fifo_is_written_not_replaced(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    reader = subprocess.Popen(["cat", str(fifo)], stdout=subprocess.PIPE)
    assert main(_scene(fifo)) == 0
    out, _ = reader.communicate(timeout=60)
    assert b"init(" in out and fifo.is_fifo()


def test_temporary_names_are_unique(tmp_path):
    first, second = Outputs(), Outputs()
    a, b = first.path(tmp_path / "timeline.png"), second.path(tmp_path / "timeline.png")
    assert a != b and a.suffix == b.suffix == ".png"
    first.discard()
    second.discard()
    assert list(tmp_path.iterdir()) == []


def test_mine_writes_all_or_none(tmp_path, capsys):
    (tmp_path / "bad").write_text("a file, not a folder")
    out = tmp_path / "m.lp"
    assert main(["mine", str(TABLE), "-o", str(out),
                 "--plot-timeline", str(tmp_path / "bad" / "t.png")]) == 2
    _one_error_line(capsys)
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad"]


def test_demo_checks_its_folder_first(tmp_path, capsys):
    afile = tmp_path / "f"
    afile.write_text("x")
    assert main(["demo", "-o", str(afile)]) == 2
    assert "folder" in _one_error_line(capsys)


def test_bom_in_a_frame_table(tmp_path):
    table = tmp_path / "bom.csv"
    table.write_bytes(b"\xef\xbb\xbf" + TABLE.read_bytes())
    out = tmp_path / "s.lp"
    assert main(_scene(out)) == 0
    assert main(["scene", str(table), "--frame", "0", "--as", "init", "-o",
                 str(tmp_path / "b.lp")]) == 0
    assert (tmp_path / "b.lp").read_text() == out.read_text().replace(str(TABLE), str(table))


def _gstl(*argv: str, code: str = "") -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    script = f"import sys\n{code}\nfrom gstl.cli import main\nsys.exit(main(sys.argv[1:]))"
    return subprocess.run([sys.executable, "-c", script, *argv], env=env, cwd=ROOT,
                          capture_output=True, text=True, timeout=600)


def test_a_closed_pipe_ends_quietly():
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    gstl = subprocess.Popen([sys.executable, "-m", "gstl.cli", "plan", str(DOMAIN), str(PROBLEM),
                             "--json"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                            cwd=ROOT)
    first = gstl.stdout.readline()
    gstl.stdout.close()  # what `| head -1` does
    err = gstl.stderr.read().decode()
    code = gstl.wait(timeout=600)
    assert first.strip() == b"{"
    assert code in (0, 141) and "Traceback" not in err and "BrokenPipe" not in err, err


def test_a_missing_extra_names_it(tmp_path):
    blocks = ROOT / "tests" / "data" / "pddl"
    domain = next(blocks.rglob("domain.pddl"))
    task = next(p for p in domain.parent.glob("*.pddl") if p.name != "domain.pddl")
    done = _gstl("import-pddl", str(domain), str(task), "-o", str(tmp_path / "f.lp"),
                 code="sys.modules['unified_planning'] = None  # as if not installed")
    assert done.returncode == 2, done.stderr
    assert done.stderr.count("\n") == 1
    assert "needs gstl[pddl]: pip install 'gstl[pddl]'" in done.stderr
    assert not (tmp_path / "f.lp").exists()


def test_numpy_warnings_stay_off_stderr_unless_verbose():
    code = ("import numpy, gstl.commands.data as d\n"
            "run = d.run\n"
            "d.run = lambda a: (numpy.log(numpy.zeros(1)), run(a))[1]\n"
            "import gstl.cli\n")
    quiet = _gstl("data", code=code)
    assert quiet.returncode == 0 and quiet.stderr == ""
    loud = _gstl("-v", "data", code=code)
    assert "divide by zero" in loud.stderr


def test_data_prints_and_copies(tmp_path, capsys):
    assert main(["data", "asp/table_setting/domain.lp"]) == 0
    path = Path(capsys.readouterr().out.strip())
    assert path.read_text() == DOMAIN.read_text()
    assert main(["data", "data/examples", "--copy", str(tmp_path), "--json"]) == 0
    copied = Path(json.loads(capsys.readouterr().out)["paths"][0])
    assert (copied / "table.csv").read_bytes() == TABLE.read_bytes()
    assert main(["data", "../etc/passwd"]) == 2
    _one_error_line(capsys)
