"""playful-sweep without a scheduler: plan (stable ids, one row per setting and seed, the
command lines), bad specs (exit 2, one line naming the spec's line; too many runs refused before
they are listed), the folder lock, exec's skipping of finished runs and keeping of a resumed
run's parts, a sweep folder moved or copied, and collect's flattening, statistics, overview
of the settings, constant metrics and survival legend on hand-made folders.
  python3 sweep_units.py BIN_DIR SCRATCH_DIR
"""

import csv
import fcntl
import json
import os
import resource
import shlex
import shutil
import subprocess
import sys
import unittest

try:
    import tomllib  # noqa: F401 (playful-sweep needs it)
except ImportError:
    print("SKIP: playful-sweep needs Python 3.11 (tomllib); this python3 is older")
    sys.exit(77)

BIN = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else ""
SCRATCH = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else ""
SWEEP = os.path.join(BIN, "playful-sweep")

SPEC = """program = "stamper"
simtime = "20s"
seeds = "11-13"
args = ["--no-plots"]
[set]
"brain.homeokinesis.epsC" = 0.1
[grid]
"stamper.mass_ratio" = [0.3, 0.5]
"stamper.foot_spacing" = [0.2, 0.24]
"""


def sweep(*args, memory=None):
    """Runs playful-sweep (with at most `memory` bytes of address space); returns (exit status,
    stdout, stderr)."""

    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))

    p = subprocess.run([sys.executable, SWEEP, *args], capture_output=True, text=True, timeout=120,
                       preexec_fn=limit if memory else None)
    return p.returncode, p.stdout, p.stderr


def write(path, text):
    """Writes a text file, making its folder."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def read_tsv(path):
    """The rows of a TSV file as dicts."""
    with open(path, encoding="utf-8", newline="") as f:
        return list(csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE))


class Scratch(unittest.TestCase):
    """A test with a fresh folder of its own under SCRATCH."""

    def setUp(self):
        self.dir = os.path.join(SCRATCH, self.id().split(".")[-1])
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)

    def spec(self, text, name="sweep.toml"):
        """Writes a spec into the test's folder; returns its path."""
        path = os.path.join(self.dir, name)
        write(path, text)
        return path


class Plan(Scratch):
    """plan: rows, ids and command lines."""

    def test_rows_are_settings_times_seeds_with_full_commands(self):
        code, out, err = sweep("plan", self.spec(SPEC), "--out", os.path.join(self.dir, "o"))
        self.assertEqual(code, 0, err)
        self.assertIn("12 runs (4 settings x 3 seeds)", out)
        rows = read_tsv(os.path.join(self.dir, "o", "runs.tsv"))
        self.assertEqual(len(rows), 12)
        self.assertEqual(list(rows[0]), ["id", "setting", "seed", "stamper.mass_ratio",
                                         "stamper.foot_spacing", "command", "out"])
        # settings in grid order (the last key fastest), seeds in order within each
        combos = [(r["stamper.mass_ratio"], r["stamper.foot_spacing"], r["seed"]) for r in rows]
        self.assertEqual(combos[:4], [("0.3", "0.2", "11"), ("0.3", "0.2", "12"),
                                      ("0.3", "0.2", "13"), ("0.3", "0.24", "11")])
        self.assertEqual(len({r["id"] for r in rows}), 12)
        self.assertEqual(len({r["setting"] for r in rows}), 4)
        r = rows[4]
        # the run's folder relative to the sweep folder; its command names where that is now
        out_dir = os.path.join(self.dir, "o", "runs", r["id"])
        self.assertEqual(r["out"], f"runs/{r['id']}")
        self.assertEqual(r["id"], f"{r['setting']}-s12")
        self.assertEqual(shlex.split(r["command"]), [
            os.path.join(BIN, "stamper"), "--quiet", "--simtime", "20s", "--seed", "12", "--out",
            out_dir, "--checkpoint-every", "10m", "--set", "brain.homeokinesis.epsC=0.1", "--set",
            "stamper.mass_ratio=0.3", "--set", "stamper.foot_spacing=0.24", "--no-plots"])

    def test_ids_are_stable(self):
        a = os.path.join(self.dir, "a")
        self.assertEqual(sweep("plan", self.spec(SPEC), "--out", a)[0], 0)
        first = read_tsv(os.path.join(a, "runs.tsv"))
        # the same spec again: the same ids
        self.assertEqual(sweep("plan", self.spec(SPEC), "--out", a)[0], 0)
        self.assertEqual([r["id"] for r in read_tsv(os.path.join(a, "runs.tsv"))],
                         [r["id"] for r in first])
        # more seeds and another checkpoint interval: the old runs keep their ids
        more = SPEC.replace('seeds = "11-13"', 'seeds = [11, 12, 13, 40]\ncheckpoint_every = "1m"')
        self.assertEqual(sweep("plan", self.spec(more, "more.toml"), "--out", a)[0], 0)
        ids = {r["id"] for r in read_tsv(os.path.join(a, "runs.tsv"))}
        self.assertEqual(len(ids), 16)
        self.assertTrue({r["id"] for r in first} <= ids)
        # another [set] value: other runs, other ids
        other = SPEC.replace("0.1", "0.2")
        self.assertEqual(sweep("plan", self.spec(other, "other.toml"), "--out", a)[0], 0)
        self.assertFalse({r["id"] for r in first} & {r["id"] for r in
                                                       read_tsv(os.path.join(a, "runs.tsv"))})

    def test_no_grid_is_one_setting(self):
        spec = 'program = "crawler"\nsimtime = 5\nseeds = 3\ncheckpoint_every = false\n'
        o = os.path.join(self.dir, "o")
        self.assertEqual(sweep("plan", self.spec(spec), "--out", o)[0], 0)
        rows = read_tsv(os.path.join(o, "runs.tsv"))
        self.assertEqual(len(rows), 1)
        self.assertNotIn("--checkpoint-every", rows[0]["command"])
        self.assertIn("--simtime 5 --seed 3", rows[0]["command"])


class BadSpec(Scratch):
    """A bad spec: exit 2, one line `error: SPEC:LINE: ...`, nothing written."""

    def check(self, text, line, words, memory=None):
        """Plans `text` and checks the error's line and words, and that no folder was made."""
        path = self.spec(text)
        o = os.path.join(self.dir, "o")
        code, out, err = sweep("plan", path, "--out", o, memory=memory)
        self.assertEqual(code, 2, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertTrue(err.startswith(f"error: {path}:{line}: "), err)
        for w in words:
            self.assertIn(w, err)
        self.assertFalse(os.path.exists(o))
        # run and submit refuse it the same way, before starting anything
        code, _, err2 = sweep("run", path, "--out", o, "--jobs", "1", memory=memory)
        self.assertEqual((code, err2), (2, err))
        self.assertFalse(os.path.exists(o))

    def test_toml_syntax(self):
        self.check(SPEC.replace('simtime = "20s"', "simtime = 20s"), 2, ["column 13"])

    def test_unknown_key(self):
        self.check(SPEC.replace("args =", "seed = 3\nargs ="), 4, ["unknown key 'seed'"])

    def test_bad_seed_range(self):
        self.check(SPEC.replace('"11-13"', '"13-11"'), 3, ["seeds", "empty range"])
        self.check(SPEC.replace('"11-13"', '"a-b"'), 3, ["seeds", "'a-b'"])
        self.check(SPEC.replace('"11-13"', "[1, 1]"), 3, ["seed twice"])

    def test_too_many_runs(self):
        # counted, not listed: 2^64 seeds and 10^8 seeds are refused in 256 MB of address space
        for seeds in ("0-18446744073709551615", "1-100000000"):
            self.check(SPEC.replace('"11-13"', f'"{seeds}"'), 3,
                       [f"seeds '{seeds}' are", "more than max_runs = 100000"], memory=256 << 20)
        # 4 settings x 30000 seeds: the grid's line
        self.check(SPEC.replace('"11-13"', '"1-30000"'), 7,
                   ["grid: 4 settings x 30000 seeds are 120000 runs", "max_runs = 100000"],
                   memory=256 << 20)
        # a lower limit of the spec's own, and a bad one
        self.check(SPEC.replace('args =', 'max_runs = 11\nargs ='), 8, ["12 runs", "max_runs = 11"])
        self.check(SPEC.replace('args =', 'max_runs = 0\nargs ='), 4, ["max_runs 0"])
        self.check(SPEC.replace('args =', 'max_runs = "many"\nargs ='), 4, ["max_runs 'many'"])

    def test_max_runs_is_the_most(self):
        o = os.path.join(self.dir, "o")
        code, out, err = sweep("plan", self.spec(SPEC.replace("args =", "max_runs = 12\nargs =")),
                               "--out", o)
        self.assertEqual(code, 0, err)
        self.assertIn("12 runs (4 settings x 3 seeds)", out)

    def test_unknown_program(self):
        self.check(SPEC.replace('"stamper"', '"no_such_program"'), 1,
                   ["unknown program 'no_such_program'"])

    def test_missing_key(self):
        self.check(SPEC.replace('simtime = "20s"\n', ""), 1, ["missing 'simtime'"])

    def test_unknown_parameter_at_its_line(self):
        self.check(SPEC.replace('"stamper.foot_spacing"', '"stamper.foot_spacin"'), 9,
                   ["unknown parameter 'stamper.foot_spacin'"])

    def test_out_of_range_value_at_its_line(self):
        self.check(SPEC.replace("0.1", "-5.0"), 6, ["brain.homeokinesis.epsC"])

    def test_grid_value_not_a_list(self):
        self.check(SPEC.replace("[0.3, 0.5]", "0.3"), 8, ["non-empty list"])

    def test_option_the_sweep_sets(self):
        self.check(SPEC.replace('["--no-plots"]', '["--seed", "4"]'), 4, ["--seed"])

    def test_bad_simtime(self):
        self.check(SPEC.replace('"20s"', '"20x"'), 2, ["--simtime"])


class Lock(Scratch):
    """Two sweeps into one folder at once are refused."""

    def test_held_lock_refuses(self):
        o = os.path.join(self.dir, "o")
        os.makedirs(o)
        fd = os.open(os.path.join(o, "sweep.lock"), os.O_RDWR | os.O_CREAT)
        fcntl.flock(fd, fcntl.LOCK_EX)
        try:
            for cmd in ("plan", "run"):
                code, _, err = sweep(cmd, self.spec(SPEC), "--out", o)
                self.assertEqual(code, 2)
                self.assertIn("another sweep is running into this folder", err)
            self.assertFalse(os.path.exists(os.path.join(o, "runs.tsv")))
        finally:
            os.close(fd)
        self.assertEqual(sweep("plan", self.spec(SPEC), "--out", o)[0], 0)


class Exec(Scratch):
    """exec runs a row once: a run whose summary says ok is not run again."""

    def test_ok_is_not_rerun_and_failed_is(self):
        spec = 'program = "crawler"\nsimtime = "2s"\nseeds = "1-2"\nargs = ["--no-plots"]\n'
        o = os.path.join(self.dir, "o")
        self.assertEqual(sweep("plan", self.spec(spec), "--out", o)[0], 0)
        rows = read_tsv(os.path.join(o, "runs.tsv"))
        code, out, err = sweep("exec", o, "1")
        self.assertEqual(code, 0, err)
        summary = os.path.join(o, rows[0]["out"], "summary.json")
        before = os.stat(summary).st_mtime_ns
        code, out, _ = sweep("exec", o, "1")
        self.assertEqual(code, 0)
        self.assertIn("already ok, not run again", out)
        self.assertEqual(os.stat(summary).st_mtime_ns, before)
        # a failed run is run again
        write(os.path.join(o, rows[1]["out"], "summary.json"), '{"status": "failed"}')
        code, out, _ = sweep("status", o)
        self.assertIn("2 runs: 1 done, 0 running, 1 failed, 0 missing", out)
        self.assertEqual(sweep("exec", o, "2")[0], 0)
        with open(os.path.join(o, rows[1]["out"], "summary.json"), encoding="utf-8") as f:
            self.assertEqual(json.load(f)["status"], "ok")
        self.assertEqual(sweep("exec", o, "3")[0], 2)


class Resume(Scratch):
    """exec resumes a failed run from its checkpoint and keeps what the first part wrote."""

    def test_resumed_run_keeps_the_first_parts_files(self):
        spec = ('program = "crawler"\nsimtime = "2s"\nseeds = 1\ncheckpoint_every = "1.5s"\n'
                'args = ["--no-plots"]\n[set]\n"reward.kind" = "speed"\n'
                '"memory.enabled" = true\n"memory.window" = 10\n"memory.warmup" = 1\n')
        o = os.path.join(self.dir, "o")
        self.assertEqual(sweep("plan", self.spec(spec), "--out", o)[0], 0)
        run = os.path.join(o, read_tsv(os.path.join(o, "runs.tsv"))[0]["out"])
        code, _, err = sweep("exec", o, "1")
        self.assertEqual(code, 0, err)
        # the first part as if it had been stopped after its checkpoint; its files marked
        write(os.path.join(run, "summary.json"), '{"status": "interrupted"}')
        first = {}
        for name in ("series.csv", "modes.csv", "memory.csv"):
            with open(os.path.join(run, name), "a", encoding="utf-8") as f:
                f.write("first part\n")
            with open(os.path.join(run, name), encoding="utf-8") as f:
                first[name] = f.read()
        code, out, err = sweep("exec", o, "1")
        self.assertEqual(code, 0, err)
        self.assertIn("resumed from 1.5 s", out)
        for name, text in first.items():
            with open(os.path.join(run, "part-1", name), encoding="utf-8") as f:
                self.assertEqual(f.read(), text, name)
            with open(os.path.join(run, name), encoding="utf-8") as f:
                self.assertNotIn("first part", f.read(), name)


class Moved(Scratch):
    """A sweep folder moved or copied: status, collect and exec find its runs in it."""

    SPEC = 'program = "crawler"\nsimtime = "2s"\nseeds = "1-2"\nargs = ["--no-plots"]\n'

    def status(self, folder):
        """status's count line of a folder."""
        code, out, err = sweep("status", folder)
        self.assertEqual(code, 0, err)
        return out.splitlines()[0]

    def collected(self, folder):
        """collect's statuses of a folder's runs."""
        code, _, err = sweep("collect", folder)
        self.assertEqual(code, 0, err)
        with open(os.path.join(folder, "sweep.csv"), encoding="utf-8", newline="") as f:
            return [r["status"] for r in csv.DictReader(f)]

    def test_moved_and_copied(self):
        o, c, m = (os.path.join(self.dir, n) for n in ("o", "c", "m"))
        self.assertEqual(sweep("plan", self.spec(self.SPEC), "--out", o)[0], 0)
        rows = read_tsv(os.path.join(o, "runs.tsv"))
        self.assertEqual(sweep("exec", o, "1")[0], 0)
        self.assertEqual(self.status(o), "2 runs: 1 done, 0 running, 0 failed, 1 missing")
        # a copy reads its own runs, not the original's
        shutil.copytree(o, c)
        write(os.path.join(o, "runs", rows[0]["id"], "summary.json"), '{"status": "failed"}')
        self.assertEqual(self.status(c), "2 runs: 1 done, 0 running, 0 failed, 1 missing")
        self.assertEqual(self.collected(c), ["ok", "missing"])
        # exec in the copy writes into the copy
        self.assertEqual(sweep("exec", c, "2")[0], 0)
        self.assertTrue(os.path.isfile(os.path.join(c, "runs", rows[1]["id"], "summary.json")))
        self.assertFalse(os.path.exists(os.path.join(o, "runs", rows[1]["id"])))
        with open(os.path.join(c, "runs", rows[1]["id"], "summary.json"), encoding="utf-8") as f:
            self.assertEqual(json.load(f)["status"], "ok")
        # moved: the runs move with it
        os.rename(c, m)
        self.assertEqual(self.status(m), "2 runs: 2 done, 0 running, 0 failed, 0 missing")
        self.assertEqual(self.collected(m), ["ok", "ok"])

    def test_older_runs_tsv_with_absolute_folders(self):
        o, m = os.path.join(self.dir, "o"), os.path.join(self.dir, "m")
        self.assertEqual(sweep("plan", self.spec(self.SPEC), "--out", o)[0], 0)
        rows = read_tsv(os.path.join(o, "runs.tsv"))
        for r in rows:
            write(os.path.join(o, r["out"], "summary.json"), summary(int(r["seed"]), [], 1.0, {}))
        shutil.copytree(o, m)
        # the original: run 1 failed, run 2 ok; the copy: run 1 ok, run 2 not there
        write(os.path.join(o, rows[0]["out"], "summary.json"), '{"status": "failed"}')
        shutil.rmtree(os.path.join(m, rows[1]["out"]))
        # the copy's runs.tsv as older versions wrote it: the absolute folders of the original
        with open(os.path.join(m, "runs.tsv"), encoding="utf-8") as f:
            text = f.read()
        for folder in (o, m):
            with open(os.path.join(m, "runs.tsv"), "w", encoding="utf-8") as f:
                f.write(text.replace("\truns/", "\t" + os.path.join(folder, "runs", "")))
            self.assertEqual(read_tsv(os.path.join(m, "runs.tsv"))[0]["out"],
                             os.path.join(folder, "runs", rows[0]["id"]))
            self.assertEqual(self.status(m), "2 runs: 1 done, 0 running, 0 failed, 1 missing")
            self.assertEqual(self.collected(m), ["ok", "missing"])
        self.assertEqual(self.status(o), "2 runs: 1 done, 0 running, 1 failed, 0 missing")


def summary(seed, crossed, distance, fractions, simulated=7200.0):
    """A summary.json's text with the given metrics."""
    return json.dumps({"program": "dog_barriers", "status": "ok", "seed": seed,
                       "simulated_s": simulated, "wall_s": 10.0 + seed,
                       "metrics": {"distance_m": distance, "barrier_crossed_s": crossed,
                                   "left_rest_s": None, "falls": 1.0,
                                   "modes": {"fractions": fractions, "windows": 10.0}}})


class Collect(Scratch):
    """collect on a hand-made folder of summary.json files with known numbers."""

    def make(self):
        """A sweep folder of 2 settings: 5 runs with known metrics, 1 missing run."""
        o = os.path.join(self.dir, "o")
        rows = ["id\tsetting\tseed\tdog.damping_factor\tcommand\tout"]
        runs = [("aaaa", "3.0", 1, [60.0, 120.0, None], 1.0, {"walk": 0.5, "rest": 0.5}),
                ("aaaa", "3.0", 2, [120.0, None, None], 2.0, {"walk": 0.25, "rest": 0.75}),
                ("aaaa", "3.0", 3, [180.0, 240.0, 300.0], 3.0, {"walk": 0.0, "rest": 1.0}),
                ("aaaa", "3.0", 4, [240.0, 600.0, None], 4.0, {"walk": 1.0, "rest": 0.0}),
                ("aaaa", "3.0", 5, [None, None, None], 10.0, {"walk": 0.5, "rest": 0.5}),
                ("bbbb", "3.5", 1, None, None, None)]
        for sid, damping, seed, crossed, dist, fr in runs:
            out = os.path.join(o, "runs", f"{sid}-s{seed}")
            rows.append(f"{sid}-s{seed}\t{sid}\t{seed}\t{damping}\ttrue\t{out}")
            if crossed is not None:
                write(os.path.join(out, "summary.json"), summary(seed, crossed, dist, fr))
        write(os.path.join(o, "runs.tsv"), "\n".join(rows) + "\n")
        return o

    def test_flattened_csv(self):
        o = self.make()
        code, out, err = sweep("collect", o)
        self.assertEqual(code, 0, err)
        with open(os.path.join(o, "sweep.csv"), encoding="utf-8", newline="") as f:
            table = list(csv.DictReader(f))
        self.assertEqual(len(table), 6)
        first = table[0]
        self.assertEqual(list(first)[:9], ["id", "setting", "seed", "status",
                                            "dog.damping_factor", "simulated_s", "wall_s",
                                            "resumed_from_s", "metrics.path_length_m"])
        self.assertEqual(first["metrics.barrier_crossed_s.0"], "60.0")
        self.assertEqual(first["metrics.barrier_crossed_s.2"], "")
        self.assertEqual(first["metrics.modes.fractions.walk"], "0.5")
        self.assertEqual(first["metrics.modes.windows"], "10.0")
        self.assertEqual(first["metrics.left_rest_s"], "")
        self.assertEqual(first["status"], "ok")
        self.assertEqual(table[5]["status"], "missing")
        self.assertEqual(table[5]["dog.damping_factor"], "3.5")
        self.assertEqual(table[5]["metrics.path_length_m"], "")

    def test_statistics_and_survival(self):
        o = self.make()
        self.assertEqual(sweep("collect", o)[0], 0)
        with open(os.path.join(o, "sweep.md"), encoding="utf-8") as f:
            md = f.read()
        # distance 1, 2, 3, 4, 10: median 3, quartiles 2 and 4, range 1 .. 10
        self.assertIn("| path_length_m | 5 | 3 | 2 | 4 | 1 | 10 |", md)
        # walk 0.5, 0.25, 0, 1, 0.5: median 0.5, quartiles 0.25 and 0.5
        self.assertIn("| modes.fractions.walk | 5 | 0.5 | 0.25 | 0.5 | 0 | 1 |", md)
        # crossings of barrier 1 at 1, 2, 3, 4 min, one never: the median at 3 min
        self.assertIn("| aaaa | dog.damping_factor=3.0 | 1 | 4/5 | 3 |", md)
        # barrier 2 at 2, 4, 10 min: 3 of 5, the survival reaches 0.4 at 10 min
        self.assertIn("| aaaa | dog.damping_factor=3.0 | 2 | 3/5 | 10 |", md)
        self.assertIn("| aaaa | dog.damping_factor=3.0 | 3 | 1/5 | not reached |", md)
        self.assertIn("## Setting bbbb: dog.damping_factor=3.5", md)
        self.assertIn("No run of this setting is ok yet.", md)
        self.assertIn("6 runs in 2 settings: 1 missing, 5 ok", md)
        if shutil.which("gnuplot"):
            self.assertIn("](survival.png)", md)
            with open(os.path.join(o, "survival.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")


class Overview(Scratch):
    """collect's sweep.md opens with the settings side by side; the metrics the same in every
    run are one line, not rows; the survival plot tells the settings apart."""

    def make(self):
        """A sweep folder of 3 settings (dog.mass the same in all): 3.0 with 3 ok runs, 3.5
        with 2 ok and 1 diverged, 4.0 with 1 ok, 1 failed and 1 missing. falls is 0 and
        modes.windows 10 in every run, walking 0 in every run of 3.0; 12 metrics differ."""
        o = os.path.join(self.dir, "o")
        rows = ["id\tsetting\tseed\tdog.damping_factor\tdog.mass\tcommand\tout"]
        runs = [("aaaa", "3.0", 1, "ok", None, 1.0, 0.0), ("aaaa", "3.0", 2, "ok", None, 2.0, 0.0),
                ("aaaa", "3.0", 3, "ok", None, 3.0, 0.0), ("bbbb", "3.5", 1, "ok", None, 5.0, 0.1),
                ("bbbb", "3.5", 2, "ok", None, 6.0, 0.3),
                ("bbbb", "3.5", 3, "diverged", None, 7.0, 0.2),
                ("cccc", "4.0", 1, "ok", 60.0, 9.0, 0.5), ("cccc", "4.0", 2, "failed", None, 0, 0),
                ("cccc", "4.0", 3, None, None, 0, 0)]
        for sid, damping, seed, status, crossed, dist, walk in runs:
            out = os.path.join(o, "runs", f"{sid}-s{seed}")
            rows.append(f"{sid}-s{seed}\t{sid}\t{seed}\t{damping}\t1.0\ttrue\t{out}")
            if status is None:
                continue
            metrics = {"distance_m": dist, "barrier_crossed_s": [crossed], "falls": 0.0,
                       "modes": {"fractions": {"walk": walk, "rest": 1 - walk}, "windows": 10.0}}
            metrics.update({f"extra_{i}": dist * (i + 1) + seed for i in range(10)})
            write(os.path.join(out, "summary.json"), json.dumps(
                {"status": status, "seed": seed, "simulated_s": 600.0, "wall_s": 1.0 + seed,
                 "metrics": metrics}))
        write(os.path.join(o, "runs.tsv"), "\n".join(rows) + "\n")
        code, _, err = sweep("collect", o)
        self.assertEqual(code, 0, err)
        with open(os.path.join(o, "sweep.md"), encoding="utf-8") as f:
            return o, f.read()

    def test_first_table_is_the_settings(self):
        _, md = self.make()
        lines = md.splitlines()
        start = next(i for i, line in enumerate(lines) if line.startswith("|"))
        table = [line.split(" | ") for line in lines[start:start + 5]]
        # the grid value that differs first (not dog.mass), the counts, then the metrics
        self.assertEqual(table[0][:7], ["| damping_factor", "setting", "runs", "ok", "diverged",
                                        "failed", "missing"])
        metrics = [c.strip(" |") for c in table[0][7:]]
        self.assertLessEqual(len(metrics), 8)
        self.assertEqual(metrics[:2], ["barriers_crossed", "path_length_m"])
        for constant in ("falls", "modes.windows", "simulated_s", "mass", "dog.mass"):
            self.assertNotIn(constant, metrics)
        # a row per setting, in plan order: its counts and median (first..third quartile)
        self.assertEqual([r[:7] for r in table[2:]], [
            ["| 3.0", "aaaa", "3", "3", "0", "0", "0"], ["| 3.5", "bbbb", "3", "2", "1", "0", "0"],
            ["| 4.0", "cccc", "3", "1", "0", "1", "1"]])
        self.assertEqual([r[8] for r in table[2:]], ["2 (1.5..2.5)", "5.5 (5.25..5.75)", "9"])
        self.assertFalse(lines[start + 5].startswith("|"))

    def test_constant_metrics_are_one_line(self):
        _, md = self.make()
        self.assertIn("The same in all 6 ok runs, and not in the tables below: 600 for "
                      "`simulated_s`; 0 for `falls`; 10 for `modes.windows`.", md)
        for row in ("| falls |", "| modes.windows |", "| simulated_s |"):
            self.assertNotIn(row, md)
        # walking is 0 in every run of 3.0: a line of that setting, not a row
        sections = md.split("\n## Setting ")
        a = next(s for s in sections if s.startswith("aaaa"))
        b = next(s for s in sections if s.startswith("bbbb"))
        self.assertIn("The same in its 3 ok runs: 0 for `barriers_crossed`, "
                      "`modes.fractions.walk`; 1 for `modes.fractions.rest`.", a)
        self.assertNotIn("| modes.fractions.walk |", a)
        self.assertIn("| modes.fractions.walk | 2 | 0.2 | 0.15 | 0.25 | 0.1 | 0.3 |", b)
        self.assertIn("| path_length_m | 3 | 2 | 1.5 | 2.5 | 1 | 3 |", a)

    def test_survival_legend_names_every_setting(self):
        o, _ = self.make()
        with open(os.path.join(o, "survival.gp"), encoding="utf-8") as f:
            plot = next(line for line in f if line.startswith("plot "))
        lines = plot[len("plot "):].split(", $")
        self.assertEqual([line.split(" title ")[1].strip().strip("'") for line in lines], [
            "damping_factor=3.0", "damping_factor=3.5 (same as damping_factor=3.0)",
            "damping_factor=4.0"])
        # a colour and a dash type of its own each
        styles = [line.split(" title ")[0].split(" lw ")[1] for line in lines]
        self.assertEqual(len(set(styles)), 3, styles)
        self.assertTrue(all(" lc rgb " in s and " dt " in s for s in styles), styles)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
