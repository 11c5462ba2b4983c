"""Bad input never gives a traceback: hypothesis corrupts the project's real input files and runs
every command that reads them through :func:`gstl.cli.main` in-process.

The property, for every reader: the exit code is 0 or 2 (1 too where "no plan" is a verdict);
on 2, stderr is one line naming an input file, with no traceback, and the output file keeps its
old content; on 0, the output parses again with the reader that consumes it. The mutations are
the ones a user's file goes through: lost, doubled or swapped lines, a truncation, a flipped
bit, a number replaced by nan/inf/-0/1e308/a huge integer/nothing, a non-UTF-8 byte, a BOM, CRLF
line ends, a NUL, very long and non-ASCII names, a term of the wrong arity or type.
"""

from __future__ import annotations

import csv
import io
import re
import tempfile
from collections.abc import Callable, Sequence
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError, loads_json, read_user_text
from gstl.frames import read_frame_table
from gstl.theory import load, read_facts
from tests.helpers.paths import ROOT

DOMAIN = ROOT / "asp" / "table_setting" / "domain.lp"
PROBLEM = ROOT / "asp" / "table_setting" / "problem.lp"
DURATIONS = ROOT / "asp" / "table_setting" / "slow_plate.lp"
RULES = ROOT / "asp" / "table_setting" / "plate_first.lp"
TABLE = ROOT / "data" / "examples" / "table.csv"
ONTOLOGY = ROOT / "data" / "ontology.txt"
REALISTIC = ROOT / "tests" / "data" / "realistic"
DEMOS = ROOT / "data" / "table_setting"
BRIEFCASE = ROOT / "tests" / "data" / "pddl" / "briefcase"

FUZZ = settings(max_examples=25, deadline=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow, HealthCheck.data_too_large])
OLD = b"% the old output, kept when a run fails\n"

# --------------------------------------------------------------------------- mutations

#: what a number or a name is replaced by
REPLACEMENTS = [b"nan", b"NaN", b"inf", b"-Infinity", b"-0", b"1e308", b"1e-320", b"9" * 40,
                b"", b"\xff", b"\xef\xbb\xbf", b"\x00", b"n" * 5000, "é日本".encode(),
                b"f(1,2)", b'"s"', b"42", b"X", b"-1"]
_NUMBER = re.compile(rb"-?\d+(?:\.\d+)?(?:e-?\d+)?")
_NAME = re.compile(rb"[A-Za-z_][A-Za-z0-9_]*")


def _pick(draw, matches: list[re.Match]) -> re.Match | None:
    return draw(st.sampled_from(matches)) if matches else None


@st.composite
def corrupted(draw, seed: bytes) -> bytes:
    """One to three corruptions of ``seed`` (its lines, bytes, numbers or names)."""
    for _ in range(draw(st.integers(1, 3))):
        seed = draw(_corrupted_once(seed))
    return seed


@st.composite
def _corrupted_once(draw, seed: bytes) -> bytes:
    op = draw(st.sampled_from(["delete", "duplicate", "swap", "truncate", "flip", "number",
                               "name", "insert", "bom", "crlf", "nul", "arity"]))
    if not seed:
        return draw(st.sampled_from(REPLACEMENTS))
    lines = seed.split(b"\n")
    at = draw(st.integers(0, len(seed) - 1))
    if op in ("delete", "duplicate", "swap"):
        k = draw(st.integers(0, len(lines) - 1))
        if op == "delete":
            del lines[k]
        elif op == "duplicate":
            lines.insert(k, lines[k])
        else:
            j = draw(st.integers(0, len(lines) - 1))
            lines[k], lines[j] = lines[j], lines[k]
        return b"\n".join(lines)
    if op == "truncate":
        return seed[:at]
    if op == "flip":
        return seed[:at] + bytes([seed[at] ^ (1 << draw(st.integers(0, 7)))]) + seed[at + 1:]
    if op in ("number", "name"):
        found = _pick(draw, list((_NUMBER if op == "number" else _NAME).finditer(seed)))
        if found is None:
            return seed
        return seed[:found.start()] + draw(st.sampled_from(REPLACEMENTS)) + seed[found.end():]
    if op == "insert":
        return seed[:at] + draw(st.sampled_from(REPLACEMENTS)) + seed[at:]
    if op == "bom":
        return b"\xef\xbb\xbf" + seed
    if op == "crlf":
        return seed.replace(b"\n", b"\r\n")
    if op == "nul":
        return seed[:at] + b"\x00" + seed[at:]
    # arity: one more argument in a term, or one less
    found = _pick(draw, list(re.finditer(rb"\(([^()\n]*)\)", seed)))
    if found is None:
        return seed
    inner = found.group(1)
    changed = inner.rsplit(b",", 1)[0] if b"," in inner and draw(st.booleans()) else inner + b", x"
    return seed[:found.start(1)] + changed + seed[found.end(1):]


# --------------------------------------------------------------------------- the property


def _run(argv: Sequence[str]) -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main([str(a) for a in argv])
        except SystemExit as stop:  # argparse
            code = stop.code
    return code, err.getvalue()


def _check(code: int, err: str, inputs: Sequence[Path], output: Path | None,
           reparse: Callable[[Path], object] | None, verdicts: tuple[int, ...] = (0, 2)) -> None:
    assert code in verdicts, (code, err)
    assert "Traceback" not in err, err
    if code == 2:
        assert err.count("\n") == 1 and err.endswith("\n") and " error: " in err, err
        assert any(str(p) in err for p in inputs), err
        if output is not None:
            if output.is_dir():
                assert not any(output.iterdir()), sorted(output.iterdir())
            else:
                assert output.read_bytes() == OLD
    elif code == 0 and output is not None and reparse is not None:
        reparse(output)


def _fresh(tmp: Path) -> Path:
    """A folder of its own for one example (hypothesis reuses the test's tmp_path)."""
    return Path(tempfile.mkdtemp(dir=tmp))


def _fuzzed(tmp: Path, seed: Path, data: bytes) -> Path:
    path = tmp / seed.name
    path.write_bytes(data)
    return path


def _output(tmp: Path, name: str) -> Path:
    path = tmp / name
    path.write_bytes(OLD)
    return path


def _facts_parse(path: Path) -> None:
    read_facts([path])


def _domain_parses(path: Path) -> None:
    load(path, need_goal=False)


def _table_parses(path: Path) -> None:
    read_frame_table(path)


def _json_parses(path: Path) -> None:
    loads_json(read_user_text(path, "JSON"), path)


# --------------------------------------------------------------------------- fact files


@pytest.fixture(scope="module")
def briefcase(tmp_path_factory) -> tuple[Path, Path]:
    """A fact file that gstl import-pddl wrote (and its problem), as the fuzz seed."""
    folder = tmp_path_factory.mktemp("briefcase")
    domain, problem = folder / "briefcase.lp", folder / "briefcase_problem.lp"
    code, err = _run(["import-pddl", BRIEFCASE / "domain.pddl", BRIEFCASE / "task01.pddl",
                      "-o", domain, "--problem-out", problem])
    assert code == 0, err
    return domain, problem


@FUZZ
@given(data=corrupted(DOMAIN.read_bytes()))
@example(data=DOMAIN.read_bytes().replace(b"term(s1).", "term(s1é).".encode()))
def test_ground_a_corrupted_domain(tmp_path, data):
    """The fact reader (clingo underneath) and the schema checks; output reparses."""
    tmp_path = _fresh(tmp_path)
    domain = _fuzzed(tmp_path, DOMAIN, data)
    out = _output(tmp_path, "ground.lp")
    code, err = _run(["ground", domain, PROBLEM, "-o", out])
    _check(code, err, [domain, PROBLEM], out, _facts_parse)


@FUZZ
@given(data=corrupted(PROBLEM.read_bytes()))
@example(data=PROBLEM.read_bytes().replace(b"goal(s1star)", "goal(é日本)".encode()))
def test_plan_a_corrupted_problem(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    problem = _fuzzed(tmp_path, PROBLEM, data)
    out = _output(tmp_path, "plan.json")
    code, err = _run(["plan", DOMAIN, problem, "--max-horizon", "4", "--plan-file", out])
    _check(code, err, [DOMAIN, problem], out, _json_parses, verdicts=(0, 1, 2))


@FUZZ
@given(data=corrupted(DURATIONS.read_bytes()))
@example(data=DURATIONS.read_bytes().replace(b"(a4,", b"(a5,"))  # named no file before
def test_plan_with_corrupted_durations(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    durations = _fuzzed(tmp_path, DURATIONS, data)
    code, err = _run(["plan", DOMAIN, PROBLEM, "--durations", durations, "--max-horizon", "4"])
    _check(code, err, [DOMAIN, PROBLEM, durations], None, None, verdicts=(0, 1, 2))


@FUZZ
@given(data=corrupted(RULES.read_bytes()))
@example(data=RULES.read_bytes() + ":- do(café, 1).\n".encode())
@example(data=b"\xef\xbb\xbf" + RULES.read_bytes())  # clingo lexes a BOM: the same abort
def test_propose_with_a_corrupted_encoding(tmp_path, data):
    """--encoding files go to clingo as they are: a non-ASCII byte outside a string, or a BOM,
    aborted the process (clingo's logger cannot decode its own report of the byte)."""
    tmp_path = _fresh(tmp_path)
    rules = _fuzzed(tmp_path, RULES, data)
    code, err = _run(["propose", DOMAIN, PROBLEM, "--encoding", rules, "--max-horizon", "4"])
    _check(code, err, [DOMAIN, PROBLEM, rules], None, None, verdicts=(0, 1, 2))


@FUZZ
@given(data=st.data())
def test_imported_pddl_facts_corrupted(tmp_path, briefcase, data):
    """A fact file import-pddl wrote, through propose (the domain) and ground (the problem)."""
    tmp_path = _fresh(tmp_path)
    domain, problem = briefcase
    which = data.draw(st.sampled_from([0, 1]))
    fuzzed = _fuzzed(tmp_path, briefcase[which],
                     data.draw(corrupted(briefcase[which].read_bytes())))
    if which == 0:
        code, err = _run(["propose", fuzzed, problem, "--max-horizon", "6"])
        _check(code, err, [fuzzed, problem], None, None, verdicts=(0, 1, 2))
    else:
        out = _output(tmp_path, "ground.lp")
        code, err = _run(["ground", domain, fuzzed, "-o", out])
        _check(code, err, [domain, fuzzed], out, _facts_parse)


@FUZZ
@given(data=corrupted(PROBLEM.read_bytes()))
def test_export_pddl_of_a_corrupted_problem(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    problem = _fuzzed(tmp_path, PROBLEM, data)
    out = tmp_path / "pddl"
    code, err = _run(["export-pddl", DOMAIN, problem, "-o", out])
    _check(code, err, [DOMAIN, problem], out if out.exists() else None, None)
    if code == 0:
        for written in out.iterdir():
            assert written.read_text().count("(") == written.read_text().count(")"), written


@FUZZ
@given(data=corrupted(DOMAIN.read_bytes()))
def test_scene_with_a_corrupted_domain(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    domain = _fuzzed(tmp_path, DOMAIN, data)
    out = _output(tmp_path, "scene.lp")
    code, err = _run(["scene", TABLE, "--frame", "0", "--as", "init", "--domain", domain,
                      "-o", out])
    _check(code, err, [domain, TABLE], out, _facts_parse)


# --------------------------------------------------------------------------- plan files


@pytest.fixture(scope="module")
def plans(tmp_path_factory) -> tuple[Path, Path]:
    """A JSON plan (gstl plan --plan-file) and an IPC plan (gstl propose), as fuzz seeds."""
    folder = tmp_path_factory.mktemp("plans")
    json_plan, ipc_plan = folder / "plan.json", folder / "plan.ipc"
    assert _run(["plan", DOMAIN, PROBLEM, "--plan-file", json_plan])[0] == 0
    assert _run(["propose", DOMAIN, PROBLEM, "--plan-file", ipc_plan,
                 "--plan-format", "ipc"])[0] == 0
    return json_plan, ipc_plan


@FUZZ
@given(data=st.data())
@example(data=None)  # "start": NaN: a ValueError traceback before JSON was read strictly
def test_validate_a_corrupted_plan_file(tmp_path, plans, data):
    tmp_path = _fresh(tmp_path)
    which = 0 if data is None else data.draw(st.sampled_from([0, 1]))
    seed = plans[which].read_bytes()
    bytes_ = (re.sub(rb'"start": \d+', b'"start": NaN', seed, count=1) if data is None
              else data.draw(corrupted(seed)))
    plan = _fuzzed(tmp_path, plans[which], bytes_)
    code, err = _run(["validate", DOMAIN, PROBLEM, plan])
    _check(code, err, [DOMAIN, PROBLEM, plan], None, None, verdicts=(0, 1, 2))
    if data is None:
        assert code == 2 and "NaN is not a JSON number" in err


# --------------------------------------------------------------------------- frame tables


def _take_slice(rows: int = 400) -> bytes:
    """The first frames of a realistic take (the whole take mines too slowly for a fuzz)."""
    return b"".join((REALISTIC / "take_1.csv").read_bytes().splitlines(keepends=True)[:rows])


@FUZZ
@given(data=corrupted(TABLE.read_bytes()))
@example(data=TABLE.read_bytes()[:200] + b"\xff" + TABLE.read_bytes()[200:])
@example(data=TABLE.read_bytes()[:200] + b"\x00" + TABLE.read_bytes()[200:])
def test_mine_a_corrupted_table(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    table = _fuzzed(tmp_path, TABLE, data)
    out = _output(tmp_path, "mined.lp")
    code, err = _run(["mine", table, "-o", out])
    _check(code, err, [table], out, _domain_parses)


@FUZZ
@given(data=corrupted(_take_slice()))
def test_mine_a_corrupted_realistic_take(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    table = tmp_path / "take_1.csv"
    table.write_bytes(data)
    out = _output(tmp_path, "mined.lp")
    code, err = _run(["mine", table, "--ontology", REALISTIC / "ontology.txt", "-o", out])
    _check(code, err, [table, REALISTIC / "ontology.txt"], out, _domain_parses)


@FUZZ
@given(data=corrupted(TABLE.read_bytes()))
@example(data=TABLE.read_bytes().replace(b"cup_1", b"c" * 140000, 1))  # _csv.Error before
def test_check_and_scene_on_a_corrupted_table(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    table = _fuzzed(tmp_path, TABLE, data)
    code, err = _run(["check", "C_E^2 (cup & N_E^back plate)", "--frames", table])
    _check(code, err, [table], None, None, verdicts=(0, 1, 2))  # 1: the formula is false
    out = _output(tmp_path, "scene.lp")
    code, err = _run(["scene", table, "--frame", "0", "--as", "goal", "-o", out])
    _check(code, err, [table], out, _facts_parse)


@FUZZ
@given(data=corrupted(ONTOLOGY.read_bytes()))
@example(data=ONTOLOGY.read_bytes() + b"cup : tool\xff\n")
def test_mine_and_check_with_a_corrupted_ontology(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    ontology = _fuzzed(tmp_path, ONTOLOGY, data)
    out = _output(tmp_path, "mined.lp")
    code, err = _run(["mine", TABLE, "--ontology", ontology, "-o", out])
    _check(code, err, [ontology, TABLE], out, _domain_parses)
    code, err = _run(["check", "C_E^2 (cup & N_E^back plate)", "--frames", TABLE,
                      "--ontology", ontology])
    _check(code, err, [ontology, TABLE], None, None, verdicts=(0, 1, 2))


# --------------------------------------------------------------------------- preprocess


@pytest.fixture(scope="module")
def boxes(tmp_path_factory) -> Path:
    """The first frames of demo1's true 2D boxes in the --boxes format (with a type column)."""
    path = tmp_path_factory.mktemp("boxes") / "boxes.csv"
    with open(DEMOS / "demo1_truth2d.csv", newline="") as source, \
            open(path, "w", newline="") as sink:
        rows = csv.DictReader(source)
        writer = csv.writer(sink)
        writer.writerow(["frame", "object", "type", "u0", "v0", "u1", "v1"])
        for row in rows:
            if int(row["frame"]) > 4:
                break
            writer.writerow([row["frame"], row["object"], row["object"].rsplit("_", 1)[0],
                             row["u0"], row["v0"], row["u1"], row["v1"]])
    return path


def _preprocess(tmp: Path, boxes: Path, profile: Path, camera: Path) -> tuple[int, str, Path]:
    out = _output(tmp, "frames.csv")
    code, err = _run(["preprocess", "--boxes", boxes, "--depth", DEMOS / "demo1_depth.npz",
                      "--profile", profile, "--camera", camera, "-o", out])
    return code, err, out


@FUZZ
@given(data=st.data())
@example(data=None)  # "epsilon": NaN was taken as a positive number
def test_preprocess_with_a_corrupted_profile_or_camera(tmp_path, boxes, data):
    tmp_path = _fresh(tmp_path)
    which = "profile.json" if data is None else data.draw(
        st.sampled_from(["profile.json", "camera.json"]))
    seed = (DEMOS / which).read_bytes()
    bytes_ = (seed.replace(b'"epsilon": 0.05', b'"epsilon": NaN') if data is None
              else data.draw(corrupted(seed)))
    fuzzed = _fuzzed(tmp_path, DEMOS / which, bytes_)
    profile, camera = tmp_path / "profile.json", tmp_path / "camera.json"
    for name in ("profile.json", "camera.json"):  # the profile names camera.json beside it
        if name != which:
            (tmp_path / name).write_bytes((DEMOS / name).read_bytes())
    code, err, out = _preprocess(tmp_path, boxes, profile, camera)
    _check(code, err, [fuzzed, boxes], out, _table_parses)
    if data is None:
        assert code == 2 and "NaN is not a JSON number" in err


@FUZZ
@given(data=st.data())
@example(data=None)  # a NaN coordinate: a ValueError traceback
def test_preprocess_corrupted_boxes(tmp_path, boxes, data):
    tmp_path = _fresh(tmp_path)
    seed = boxes.read_bytes()
    bytes_ = (re.sub(rb"\n(\d+,\w+,\w+,)\d+", rb"\n\1nan", seed, count=1) if data is None
              else data.draw(corrupted(seed)))
    fuzzed = _fuzzed(tmp_path, boxes, bytes_)
    code, err, out = _preprocess(tmp_path, fuzzed, DEMOS / "profile.json",
                                 DEMOS / "camera.json")
    _check(code, err, [fuzzed, DEMOS / "profile.json"], out, _table_parses)
    if data is None:
        assert code == 2 and "line 2" in err


# --------------------------------------------------------------------------- PDDL


@FUZZ
@given(data=st.data())
@example(data=None)  # a vertical tab: "PDDL syntax error: 'str' object has no attribute 'value'"
def test_import_a_corrupted_pddl_domain_or_task(tmp_path, data):
    tmp_path = _fresh(tmp_path)
    which = "domain.pddl" if data is None else data.draw(
        st.sampled_from(["domain.pddl", "task01.pddl"]))
    seed = (BRIEFCASE / which).read_bytes()
    bytes_ = (seed.replace(b"(forall (?o - portable)\n", b"(forall (?o - portable)\x0b", 1)
              if data is None else data.draw(corrupted(seed)))
    fuzzed = _fuzzed(tmp_path, BRIEFCASE / which, bytes_)
    domain = fuzzed if which == "domain.pddl" else BRIEFCASE / "domain.pddl"
    task = fuzzed if which == "task01.pddl" else BRIEFCASE / "task01.pddl"
    out, problem = _output(tmp_path, "facts.lp"), _output(tmp_path, "problem.lp")
    code, err = _run(["import-pddl", domain, task, "-o", out, "--problem-out", problem])
    _check(code, err, [domain, task], out, None, verdicts=(0, 1, 2))
    if data is None:
        assert code == 2 and "line 13, column 41: control character U+000B" in err, err
    if code == 0:
        load(out, problem)
    else:
        assert problem.read_bytes() == OLD


# --------------------------------------------------------------------------- synth scripts


def _script_seed() -> bytes:
    import json

    script = loads_json(read_user_text(DEMOS / "demo1.json", "demo"))["script"]
    return json.dumps(script, indent=1).encode()


@FUZZ
@given(data=corrupted(_script_seed()))
@example(data=b"[]")            # AttributeError: 'list' object has no attribute 'get'
@example(data=_script_seed().replace(b'"duration": 25.329', b'"duration": NaN'))
def test_a_corrupted_synth_script(tmp_path, data):
    """gstl synth --script's reader (rendering takes seconds, so the reader runs alone here;
    the CLI runs on the examples that fail before rendering)."""
    from gstl.video.synth import Script, script_from_json

    tmp_path = _fresh(tmp_path)
    path = _fuzzed(tmp_path, Path("script.json"), data)
    try:
        script = script_from_json(loads_json(read_user_text(path, "script"), path), str(path))
    except GstlError as error:
        assert str(path) in str(error) and "\n" not in str(error)
        out = tmp_path / "out"
        code, err = _run(["synth", "--script", path, "-o", out])
        _check(code, err, [path], None, None)
        assert code == 2 and not (out.exists() and any(out.iterdir()))
    else:
        assert isinstance(script, Script) and script_from_json(script.to_dict()) == script
