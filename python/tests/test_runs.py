"""playful.runs, playful.spec and playful.collect: run and sweep folders read back (a small sweep
written by the test with known numbers), the pure parts imported without the compiled module
nor numpy, a spec checked, and collect's statistics, overview of the settings and choice of its
columns."""

import csv
import fcntl
import gzip
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from playful import collect, runs, spec

PACKAGE = Path(runs.__file__).resolve().parent


def write_run(folder: Path, summary: dict, modes=None, series=None, gz=False, memory=None):
    """A run's folder: summary.json, and modes.csv, series.csv[.gz] and memory.csv as given
    (lists of rows, the header first)."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "summary.json").write_text(json.dumps(summary))
    for name, rows in (("modes.csv", modes), ("memory.csv", memory)):
        if rows is not None:
            with open(folder / name, "w", newline="") as f:
                csv.writer(f).writerows(rows)
    if series is not None:
        opener = gzip.open if gz else open
        with opener(folder / ("series.csv.gz" if gz else "series.csv"), "wt", newline="") as f:
            csv.writer(f).writerows(series)


def write_sweep(folder: Path, grid_key: str, rows: list) -> None:
    """A runs.tsv of playful-sweep: rows of (id, setting, seed, grid value)."""
    folder.mkdir(parents=True, exist_ok=True)
    lines = ["\t".join(["id", "setting", "seed", grid_key, "command", "out"])]
    for rid, setting, seed, value in rows:
        lines.append("\t".join([rid, setting, str(seed), value, f"prog --seed {seed}",
                                str(folder / "runs" / rid)]))
    (folder / "runs.tsv").write_text("\n".join(lines) + "\n")


@pytest.fixture
def sweep(tmp_path):
    """Four runs: seeds 1 and 2 of snake.kind planar and servo3d; planar 1 ok, planar 2
    diverged, servo3d 1 without a summary (failed: it has sweep-run.json), servo3d 2 never
    started."""
    folder = tmp_path / "sweep"
    write_sweep(folder, "snake.kind", [("a-s1", "a", 1, "planar"), ("a-s2", "a", 2, "planar"),
                                       ("b-s1", "b", 1, "servo3d"), ("b-s2", "b", 2, "servo3d")])
    write_run(folder / "runs" / "a-s1",
              {"program": "snake", "status": "ok", "seed": 1, "simulated_s": 10.0,
               "metrics": {"distance_m": 2.5}, "parameters": {"controller.epsC": 0.1}},
              modes=[["start_s", "label", "lag_rad"], [0, "rest", ""], [5, "wave", "0.5"]],
              series=[["t", "x"], [0, 1.5], [0.05, 2.5]], gz=True,
              memory=[["slot", "window_s", "value"], [0, 5, 0.25]])
    write_run(folder / "runs" / "a-s2", {"status": "diverged", "seed": 2,
                                         "parameters": {"brain.homeokinesis.epsC": 0.2}})
    (folder / "runs" / "b-s1").mkdir(parents=True)
    (folder / "runs" / "b-s1" / "sweep-run.json").write_text("{}")
    return folder


def test_a_sweep_folder_read_back(sweep):
    s = runs.load_sweep(sweep)
    assert s.grid_keys == ["snake.kind"] and len(s.rows) == 4
    row = s.find(seed=1, kind="servo3d")
    assert row["id"] == "b-s1" and s.find(seed=1, **{"snake.kind": "servo3d"}) is row
    assert s.find(seed=3) is None and s.find(seed=1, kind="flatfoot") is None
    assert s.folder(row) == sweep / "runs" / "b-s1"
    assert [s.state(r) for r in s.rows] == ["ok", "diverged", "failed", "missing"]
    assert s.run(row) is None and s.run(None) is None
    r = s.run(s.find(seed=1, kind="planar"))
    assert r.status == "ok" and r.metrics["path_length_m"] == 2.5
    # an older run's name is read as today's; asked for, it names the new one
    with pytest.raises(KeyError, match="distance_m: renamed to path_length_m"):
        r.metrics["distance_m"]


def test_a_running_run_is_running(sweep):
    out = sweep / "runs" / "b-s2"
    out.mkdir(parents=True)
    fd = os.open(out / "run.lock", os.O_RDWR | os.O_CREAT)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        assert runs.run_state(out) == "running"
    finally:
        os.close(fd)
    assert runs.run_state(out) == "missing"


def test_a_folder_that_is_not_a_sweep(tmp_path):
    with pytest.raises(runs.UsageError, match="no runs.tsv"):
        runs.load_sweep(tmp_path)
    (tmp_path / "runs.tsv").write_text("a\tb\n1\t2\n")
    with pytest.raises(runs.UsageError, match="not a runs.tsv of playful-sweep"):
        runs.load_sweep(tmp_path)


def test_a_run_folder_read_back_in_plain_python(sweep):
    r = runs.load_run(sweep / "runs" / "a-s1", pandas=False)
    assert r.windows == [(0.0, "rest"), (5.0, "wave")]
    assert r.mode_rows[1]["lag_rad"] == "0.5"
    assert list(r.series["x"]) == [1.5, 2.5]  # from series.csv.gz
    assert list(r.memory["value"]) == [0.25]
    assert runs.load_run(sweep / "runs" / "a-s2").modes is None


def test_renamed_parameters_are_found_by_either_name(sweep):
    old = runs.load_run(sweep / "runs" / "a-s1")
    new = runs.load_run(sweep / "runs" / "a-s2")
    for name in ("controller.epsC", "brain.homeokinesis.epsC"):
        assert old.parameter(name) == 0.1 and new.parameter(name) == 0.2
    assert old.parameter("world.gravity", 9.81) == 9.81
    assert runs.parameter_names("dep.kappa") == ["dep.kappa", "brain.dep.kappa"]
    # an old sweep's grid column by the new name, and a new one's by the old name
    for column, key in (("controller.factorS", "brain.homeokinesis.factorS"),
                        ("brain.homeokinesis.factorS", "controller.factorS")):
        assert runs.grid_matches({"seed": "1", column: "0.0"}, key, "0.0")
        assert not runs.grid_matches({"seed": "1", column: "0.0"}, key, "1.0")
    assert not runs.grid_matches({"seed": "1", "dep.kappa": "2"}, "brain.homeokinesis.kappa", "2")
    assert runs.parameter_names("brain.constant.value") == ["brain.constant.value",
                                                             "constant.value"]


def test_the_pure_parts_import_without_the_module_nor_numpy(tmp_path, sweep):
    # a copy of the package's Python files alone, numpy made unimportable
    copy = tmp_path / "pkg" / "playful"
    copy.mkdir(parents=True)
    for f in PACKAGE.rglob("*.py"):
        dst = copy / f.relative_to(PACKAGE)
        dst.parent.mkdir(parents=True, exist_ok=True)
        dst.write_text(f.read_text())
    code = f"""
import sys
sys.modules["numpy"] = None
import playful
s = playful.load_sweep({str(sweep)!r})
print(s.state(s.rows[0]), playful.load_run(s.folder(s.rows[0])).windows)
try:
    playful.Experiment
except ImportError as e:
    print("ImportError:", e)
"""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=str(copy.parent)), cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0] == "ok [(0.0, 'rest'), (5.0, 'wave')]"
    assert lines[1].startswith("ImportError: playful.Experiment is not available")


def test_a_spec_checked(tmp_path):
    program = tmp_path / "prog"
    program.write_text("#!/bin/sh\nexit 0\n")
    program.chmod(0o755)
    path = tmp_path / "s.toml"
    path.write_text('program = "prog"\nsimtime = "1m"\nseeds = "3-4"\n'
                    '[grid]\n"brain.dep.kappa" = [1.1, 2]\n')
    s = spec.Spec(str(path), [str(tmp_path)])
    assert s.seeds == [3, 4] and s.program_path == str(program)
    assert s.settings() == [{"brain.dep.kappa": "1.1"}, {"brain.dep.kappa": "2"}]
    assert s.command(s.settings()[1], 4, "o")[-2:] == ["--set", "brain.dep.kappa=2"]
    path.write_text('program = "prog"\nsimtime = "1m"\nseeds = "4-3"\n')
    with pytest.raises(spec.SpecError, match=r"s.toml:3: seeds '4-3' is an empty range"):
        spec.Spec(str(path), [str(tmp_path)])
    # more runs than max_runs (100000 by default), counted before they are listed
    path.write_text('program = "prog"\nsimtime = "1m"\nseeds = "1-60000"\n'
                    '[grid]\n"brain.dep.kappa" = [1.1, 2]\n')
    with pytest.raises(spec.SpecError, match=r"s.toml:4: grid: 2 settings x 60000 seeds are "
                       r"120000 runs, more than max_runs = 100000"):
        spec.Spec(str(path), [str(tmp_path)])
    path.write_text('program = "prog"\nsimtime = "1m"\nseeds = "1-60000"\nmax_runs = 120000\n'
                    '[grid]\n"brain.dep.kappa" = [1.1, 2]\n')
    assert len(spec.Spec(str(path), [str(tmp_path)]).seeds) == 60000
    path.write_text('program = "prog"\nsimtime = "1m"\nseeds = "0-18446744073709551615"\n')
    with pytest.raises(spec.SpecError, match=r"s.toml:3: seeds '0-18446744073709551615' are "
                       r"18446744073709551616 runs"):
        spec.Spec(str(path), [str(tmp_path)])


def test_collect_writes_the_statistics(tmp_path):
    folder = tmp_path / "sweep"
    write_sweep(folder, "dog.x", [(f"a-s{i}", "a", i, "1") for i in range(1, 5)])
    for i, (crossed, speed) in enumerate([(120.0, 1.0), (60.0, 2.0), (None, 4.0), (240.0, 3.0)], 1):
        write_run(folder / "runs" / f"a-s{i}", {"status": "ok", "simulated_s": 600.0, "metrics": {
            "mean_speed_mps": speed, "barrier_crossed_s": [crossed]}})
    assert collect.collect(folder) == 4
    rows = list(csv.DictReader(open(folder / "sweep.csv")))
    assert [r["metrics.mean_speed_mps"] for r in rows] == ["1.0", "2.0", "4.0", "3.0"]
    assert rows[2]["metrics.barrier_crossed_s.0"] == ""
    md = (folder / "sweep.md").read_text()
    # median 2.5, quartiles 1.75 and 3.25 (inclusive); Kaplan-Meier: 3 of 4 crossed, S falls
    # to 0.5 at 120 s (1 - 1/4, then 2/3 of it) = 2 min
    assert "| mean_speed_mps | 4 | 2.5 | 1.75 | 3.25 | 1 | 4 |" in md
    assert "| a | dog.x=1 | 1 | 3/4 | 2 |" in md
    # the overview first: one setting, dog.x the same in all (no column), the metrics that differ
    # (barrier_crossed_s.0 is null in a run: not a column)
    lines = md.splitlines()
    assert lines[4:7] == ["| setting | runs | ok | diverged | failed | barriers_crossed | "
                          "mean_speed_mps |", "|---|---|---|---|---|---|---|",
                          "| a | 4 | 4 | 0 | 0 | 1 (0.75..1) | 2.5 (1.75..3.25) |"]
    assert "The same in all 4 ok runs, and not in the tables below: 600 for `simulated_s`." in md
    assert "| simulated_s |" not in md
    curve = collect.kaplan_meier([(1.0, True), (2.0, False), (3.0, True)])
    assert curve == [(0.0, 1.0), (1.0, pytest.approx(2 / 3)), (3.0, 0.0)]


def test_overview_columns_headline_first_then_the_settings_apart():
    # 2 settings of 2 runs: "apart" differs between them 10 times more than within them, "noise"
    # less than within; "copy" is distance_m in every run, "same" and "zero" never differ
    def run(distance, apart, noise, fallen):
        return {"wall_s": 5.0 + noise, "metrics.noise": noise, "metrics.copy": distance,
                "metrics.apart": apart, "metrics.same": 3.0, "metrics.zero": 0.0,
                "metrics.path_length_m": distance, "metrics.fallen_fraction": fallen}

    a = [run(1.0, 10.0, 0.0, 0.0), run(2.0, 11.0, 5.0, 0.1)]
    b = [run(3.0, 20.0, 1.0, 0.0), run(4.0, 21.0, 6.0, 0.1)]
    columns = list(a[0])
    assert collect.overview_columns(a + b, [a, b], columns) == [
        "metrics.fallen_fraction", "metrics.path_length_m", "metrics.apart", "metrics.noise"]
    # at most 8, the headline ones first
    for run_ in a + b:
        run_.update({f"metrics.x{i}": run_["metrics.apart"] * i for i in range(1, 11)})
    shown = collect.overview_columns(a + b, [a, b], list(a[0]))
    assert len(shown) == 8 and shown[:2] == ["metrics.fallen_fraction", "metrics.path_length_m"]
    # a metric missing in an ok run is not a column
    del b[1]["metrics.apart"]
    assert "metrics.apart" not in collect.overview_columns(a + b, [a, b], columns)
