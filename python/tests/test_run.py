"""playful.run and playful.load_run: the programs' whole runs in this process, their outputs
read back with and without pandas."""

import json
import sys

import numpy as np
import pytest

import playful
from conftest import cli_error, run_program


def test_run_writes_what_the_program_writes(bin_dir, tmp_path):
    s = playful.run("crawler", simtime="10s", seed=3, out=tmp_path / "py",
                    set={"brain.homeokinesis.epsC": 0.05}, plots=False)
    assert s["status"] == "ok" and s["program"] == "crawler" and s["seed"] == 3
    assert s["parameters"]["brain.homeokinesis.epsC"] == 0.05
    p = run_program(bin_dir, "crawler", "--simtime", "10s", "--seed", "3", "--set",
                    "brain.homeokinesis.epsC=0.05", "--no-plots", "--quiet", "--out",
                    str(tmp_path / "cli"))
    assert p.returncode == 0, p.stderr
    for name in ("series.csv", "modes.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert s["metrics"] == cli["metrics"]


def test_run_with_plots_checkpoints_and_resume(tmp_path):
    s = playful.run("sphere", simtime="4s", out=tmp_path / "a", checkpoint_every="2s",
                    series_format="csv.gz", record_interval=0.1)
    assert s["status"] == "ok"
    assert (tmp_path / "a" / "plot.gp").is_file()
    assert (tmp_path / "a" / "series.csv.gz").is_file()
    assert (tmp_path / "a" / "checkpoint.json").is_file()
    r = playful.run("sphere", simtime="6s", out=tmp_path / "b",
                    resume=tmp_path / "a" / "checkpoint.json", plots=False)
    assert r["resumed"]["from_s"] == pytest.approx(4.0)
    assert r["simulated_s"] == pytest.approx(6.0)


def test_run_bad_input_is_a_value_error_and_writes_nothing(bin_dir, tmp_path):
    expected = cli_error(bin_dir, "sphere", "--set", "world.gravity=-2")
    with pytest.raises(ValueError) as err:
        playful.run("sphere", simtime="1s", out=tmp_path / "x", set={"world.gravity": -2})
    assert str(err.value) == expected
    assert not (tmp_path / "x").exists()
    with pytest.raises(ValueError, match="--simtime"):
        playful.run("sphere", simtime="ten minutes", out=tmp_path / "x")
    with pytest.raises(ValueError, match="unknown program"):
        playful.run("nope", out=tmp_path / "x")


def test_run_diverged(tmp_path):
    with pytest.raises(playful.Diverged) as err:
        playful.run("crawler", simtime="20s", out=tmp_path, set={"world.max_speed": 0.05},
                    plots=False)
    d = err.value
    assert d.body.startswith("crawler") and 0 < d.time < 20
    assert d.summary["status"] == "diverged" and str(d) == d.summary["message"]
    assert (tmp_path / "series.csv").is_file()


def test_one_dim_runs_whole(tmp_path):
    s = playful.run("one_dim", simtime="2000steps", out=tmp_path, plots=False)
    assert s["status"] == "ok" and "c_final" in s["metrics"]
    r = playful.load_run(tmp_path, pandas=False)
    assert r.series.dtype.names[:3] == ("step", "t", "c")
    assert r.modes is None


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    playful.run("wheeled", simtime="12s", seed=2, out=out, plots=False)
    return out


def test_load_run_without_pandas(finished):
    r = playful.load_run(finished, pandas=False)
    assert r.status == "ok" and r.program == "wheeled" and r.summary["seed"] == 2
    assert "path_length_m" in r.metrics and r.parameters["world.gravity"] == 9.81
    s = r.series
    assert isinstance(s, np.ndarray) and s.dtype.names[0] == "t"
    assert all(s.dtype[n] == np.float64 for n in s.dtype.names)
    assert len(s) == 241  # t = 0, 0.05, ..., 12
    assert s["t"][-1] == pytest.approx(12.0)
    m = r.modes
    assert m.dtype.names[:2] == ("start_s", "label") and m["label"].dtype.kind == "U"
    assert len(m) == 2  # windows of 5 s
    assert "Run(" in repr(r)


def test_load_run_falls_back_when_pandas_is_missing(finished, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    r = playful.load_run(finished)
    assert isinstance(r.series, np.ndarray) and isinstance(r.modes, np.ndarray)
    with pytest.raises(ImportError):
        playful.load_run(finished, pandas=True).series


def test_load_run_with_pandas(finished):
    pd = pytest.importorskip("pandas")
    r = playful.load_run(finished)
    assert isinstance(r.series, pd.DataFrame) and isinstance(r.modes, pd.DataFrame)
    plain = playful.load_run(finished, pandas=False)
    assert list(r.series.columns) == list(plain.series.dtype.names)
    assert np.array_equal(r.series["body_x"].to_numpy(), plain.series["body_x"])
    assert r.modes["label"].tolist() == plain.modes["label"].tolist()


def test_load_run_of_a_folder_without_a_run(tmp_path):
    with pytest.raises(FileNotFoundError):
        playful.load_run(tmp_path)


def test_ctrl_c_stops_a_run_with_its_outputs_written(tmp_path):
    import os
    import signal
    import threading

    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            playful.run("dog_barriers", simtime="2h", out=tmp_path, plots=False)
    finally:
        timer.cancel()
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["status"] == "interrupted" and 0 < summary["simulated_s"] < 7200
    # Python's own handler is back
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_ctrl_c_stops_a_step():
    import os
    import signal
    import threading

    e = playful.Experiment("dog_barriers", seed=1)
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            e.step(10**8)
    finally:
        timer.cancel()
    assert 0 < e.steps < 10**8
    e.step(10)  # and it goes on
