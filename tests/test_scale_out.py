"""Scale-out: preprocessing and mining on local processes and on a local Dask cluster give the
serial results, byte for byte."""

from __future__ import annotations

import shutil

import pytest

from gstl.cli import main

distributed = pytest.importorskip("distributed", reason="needs gstl[dask]")
pytestmark = pytest.mark.slow  # a local Dask cluster and video preprocessing


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as local:
        yield local.scheduler_address


@pytest.fixture
def videos(root, tmp_path):
    """Two short recordings (the unset table under two names), with depth and camera."""
    folder = root / "data" / "table_setting"
    out = []
    for name in ("first", "second"):
        shutil.copy(folder / "unset.mp4", tmp_path / f"{name}.mp4")
        shutil.copy(folder / "unset_depth.npz", tmp_path / f"{name}_depth.npz")
        shutil.copy(folder / "unset.json", tmp_path / f"{name}.json")
        out.append(str(tmp_path / f"{name}.mp4"))
    return out


def _tables(folder):
    return {p.name: p.read_text() for p in sorted(folder.glob("*.csv"))}


def test_preprocess_serial_processes_and_dask_agree(root, videos, tmp_path, cluster):
    profile = str(root / "data" / "table_setting" / "profile.json")
    runs = {"serial": [], "jobs": ["--jobs", "2"], "dask": ["--scheduler", cluster]}
    outputs = {}
    for name, extra in runs.items():
        assert main(["-q", "preprocess", *videos, "--profile", profile,
                     "-o", str(tmp_path / name), *extra]) == 0
        outputs[name] = _tables(tmp_path / name)
    assert len(outputs["serial"]) == 2
    assert outputs["serial"] == outputs["jobs"] == outputs["dask"]


def test_mine_serial_processes_and_dask_agree(root, tmp_path, cluster, capsys):
    tables = [str(root / "tests" / "data" / "mining" / f"approach_{x}.csv") for x in "ab"]
    facts = {}
    for name, extra in {"serial": [], "jobs": ["--jobs", "2"],
                        "dask": ["--scheduler", cluster]}.items():
        out = tmp_path / f"{name}.lp"
        assert main(["-q", "mine", *tables, "-o", str(out), *extra]) == 0
        facts[name] = out.read_text()
    assert facts["serial"] == facts["jobs"] == facts["dask"]
    assert "action(move_fork_1)." in facts["serial"]


def test_unreachable_scheduler_is_a_clear_error(root, tmp_path, capsys):
    tables = [str(root / "tests" / "data" / "mining" / "approach_a.csv")]
    code = main(["mine", *tables, "-o", str(tmp_path / "x.lp"),
                 "--scheduler", "tcp://127.0.0.1:9"])
    assert code == 2
    assert "Dask scheduler" in capsys.readouterr().err
    assert not (tmp_path / "x.lp").exists()
