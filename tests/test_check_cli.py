"""``gstl check`` end to end: output, exit codes, and one-line errors for bad input."""

from __future__ import annotations

import json

import pytest

from gstl.cli import main
from gstl.resources import data_dir

TABLE = str(data_dir() / "examples" / "table.csv")
HEADER = "frame,object,type,x0,x1,y0,y1,z0,z1\n"


def test_readme_command_prints_intervals(capsys):
    assert main(["check", "C_E^2 (cup & N_E^back plate)", "--frames", TABLE]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("[0, ")
    assert out[-1] == "at frame 0: holds"


def test_exit_one_when_it_does_not_hold_at_the_frame(capsys):
    assert main(["check", "C_E^2 (cup & N_E^top plate)", "--frames", TABLE]) == 1
    assert main(["check", "C_E^2 (cup & N_E^top plate)", "--frames", TABLE, "--at", "119"]) == 0
    assert main(["check", "C_E^2 (cup & N_E^left plate)", "--frames", TABLE]) == 1
    assert "never holds in frames 0..119" in capsys.readouterr().out


def test_json_output(capsys):
    code = main(["check", "<>_[0,100] C_E^2 (cup & N_E^top plate)", "--frames", TABLE,
                 "--json", "--ontology", str(data_dir() / "ontology.txt")])
    result = json.loads(capsys.readouterr().out)
    assert code == 0 and result["holds"] is True and result["at"] == 0
    assert result["frames"] == [0, 119] and result["intervals"][0][0] == 0


def test_eps_changes_neighbours(capsys):
    assert main(["check", "C_E^2 (cup & N_E^back plate)", "--frames", TABLE,
                 "--eps", "0.01"]) == 1  # a 4 cm gap is no longer "near"


def _error(capsys, argv):
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    return err


@pytest.mark.parametrize(("formula", "needle"), [
    ("C_E^2 (cup & N_E^sideways plate)", "sideways"),
    ("C_E^2 (cup & N_E^back plate", "column"),
    ("[]_[5,2] cup", "column"),
    ("cup U^x plate", "column"),
    ("[]_[t1,t2] cup", "instantiate parameters first: t1, t2"),
    ("C_E mug", "unknown atomic predicate 'mug'"),
])
def test_bad_formulas(capsys, formula, needle):
    assert needle in _error(capsys, ["check", formula, "--frames", TABLE])


def test_bad_tables(capsys, tmp_path):
    missing = tmp_path / "missing.csv"
    missing.write_text("frame,object,type,x0,x1,y0,y1,z0\n0,cup_1,cup,0,1,0,1,0\n")
    err = _error(capsys, ["check", "cup", "--frames", str(missing)])
    assert "missing.csv" in err and "z1" in err
    text = tmp_path / "text.csv"
    text.write_text(HEADER + "0,cup_1,cup,0,1,0,wide,0,1\n")
    err = _error(capsys, ["check", "cup", "--frames", str(text)])
    assert "line 2" in err and "not numeric" in err
    mug = tmp_path / "mug.csv"
    mug.write_text(HEADER + "0,mug_1,mug,0,1,0,1,0,1\n")
    err = _error(capsys, ["check", "cup", "--frames", str(mug)])
    assert "mug.csv" in err and "'mug'" in err
    err = _error(capsys, ["check", "cup", "--frames", str(tmp_path / "none.csv")])
    assert "none.csv" in err


def test_at_out_of_range(capsys):
    err = _error(capsys, ["check", "C_E cup", "--frames", TABLE, "--at", "500"])
    assert "--at 500" in err and "0..119" in err


def test_bad_ontology(capsys, tmp_path):
    bad = tmp_path / "ont.txt"
    bad.write_text("cup tool\n")
    err = _error(capsys, ["check", "cup", "--frames", TABLE, "--ontology", str(bad)])
    assert "ont.txt" in err and "line 1" in err
