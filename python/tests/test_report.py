"""playful.report: the tables of docs/results.md made from a small fixture sweep that the test
writes (known numbers, checked cell by cell), the document's blocks rewritten and the text
around them kept, --only, the checks of the definitions, the statistics; and the real
definitions against the real document."""

import datetime
import re
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import playful
from playful import report
from playful.report import stats
from playful.report.document import Context, blocks_of, render
from playful.report.data import Data, load_definitions
from playful.runs import UsageError

SOURCE = Path(os.environ.get("PLAYFUL_SOURCE_DIR", Path(__file__).resolve().parents[2]))

DEFINITIONS = """
[[block]]
name = "dog"
kind = "barrier"
title = "Dog, seeds 11-13"
runs = { group = "dog", seeds = "11-13" }
windows = true

[[block]]
name = "speed"
kind = "speed_pair"
title = "Sphere rewarded for speed"
base = { group = "sphere", seeds = "1-6" }
rows = [{ name = "speed", runs = { group = "sphere_speed", seeds = "1-6" } }]

[[block]]
name = "modes"
kind = "modes"
title = "Modes of the planar snake"
runs = { group = "snake", seeds = "1-2", grid = { kind = "planar" } }
after = 10

[[block]]
name = "footer"
kind = "footer"
"""

DOC = """# Results

Claim and reading, kept as they are.

<!-- report: dog -->
OLD DOG
<!-- /report -->

Between the blocks.

<!-- report: speed -->
<!-- /report -->

<!-- report: modes -->
<!-- /report -->

<!-- report: footer -->
<!-- /report -->
"""


def write_group(out: Path, group: str, runs: list, grid_key=None):
    """A group's sweep folder: runs.tsv and each run's summary.json (and modes.csv), from
    (seed, grid value or None, metrics, modes rows or None)."""
    folder = out / group
    cols = ["id", "setting", "seed"] + ([grid_key] if grid_key else []) + ["command", "out"]
    lines = ["\t".join(cols)]
    for seed, value, metrics, modes in runs:
        rid = f"{value or 'x'}-s{seed}"
        lines.append("\t".join([rid, value or "x", str(seed)] + ([value] if grid_key else [])
                               + [f"prog --seed {seed}", str(folder / "runs" / rid)]))
        run = folder / "runs" / rid
        run.mkdir(parents=True)
        (run / "summary.json").write_text(json.dumps(
            {"seed": seed, "status": "ok", "simulated_s": 7200.0, "metrics": metrics}))
        if modes:
            windows = "".join(f"{t},{lab}\n" for t, lab in modes)
            (run / "modes.csv").write_text("start_s,label\n" + windows)
    (folder / "runs.tsv").write_text("\n".join(lines) + "\n")


@pytest.fixture
def setup(tmp_path):
    """OUT with the groups dog (seeds 11 and 12 of 11-13), sphere and sphere_speed (1-6) and
    snake (planar, 1-2); the definitions in specs/tables, a spec per group; the document."""
    out, specs = tmp_path / "out", tmp_path / "specs"
    (specs / "tables").mkdir(parents=True)
    (specs / "tables" / "t.toml").write_text(DEFINITIONS)
    for g in ("dog", "sphere", "sphere_speed", "snake"):
        (specs / f"{g}.toml").write_text("")
    barrier = dict(left_rest_s=10.3, falls=1, recoveries=1, longest_fall_s=40.7,
                   fallen_fraction=0.006, final_ring=3, max_ring=3, mean_tle_last_min=0.721,
                   mean_model_error_last_min=0.493)
    write_group(out, "dog", [
        (11, None, dict(barrier, barrier_crossed_s=[200.0, 700.0, 1500.0], mean_activity=0.4),
         None),
        (12, None, dict(barrier, barrier_crossed_s=[100.0, 968.0, None], mean_activity=0.5), None)])
    write_group(out, "sphere", [(s, None, {"mean_speed_mps": float(s)}, None) for s in range(1, 7)])
    write_group(out, "sphere_speed", [(s, None, {"mean_speed_mps": float(s + 1 + (s == 6))}, None)
                                      for s in range(1, 7)])
    modes = lambda rest, first: {"modes": {  # noqa: E731
        "fractions": {"rest": rest, "wave": 1 - rest}, "first_s": {"rest": 0.0, "wave": first},
        "switches_per_min": 2.0, "mean_dominant_hz": 0.5, "mean_participation": 1.5,
        "mean_pi_nats": 3.25, "mean_unstable": 0.0}}
    write_group(out, "snake", [
        (1, "planar", modes(0.5, 5.0), [(0, "rest"), (5, "wave"), (10, "rest"), (15, "wave")]),
        (2, "planar", modes(0.25, 900.0), [(0, "rest"), (5, "wave"), (10, "wave"), (15, "wave")])],
        grid_key="snake.kind")
    doc = tmp_path / "docs" / "results.md"
    doc.parent.mkdir()
    doc.write_text(DOC)
    return out, specs, doc


def rows(block: str, table: int = 0) -> list:
    """The cells of a block's table (the header first, the separator dropped)."""
    tables, current = [], None
    for line in block.splitlines():
        if line.startswith("|"):
            if current is None:
                current = []
                tables.append(current)
            if not set(line) <= set("|-"):
                current.append([c.strip() for c in line.strip()[1:-1].split("|")])
        else:
            current = None
    return tables[table]


def make(setup, only=()):
    out, specs, doc = setup
    definitions = load_definitions(specs / "tables")
    ctx = Context(bin=Path("/nonexistent"), doc=doc, scratch=out / "pictures", only=set(only))
    text, made = render(definitions, doc.read_text(), Data(out), ctx,
                        date=datetime.date(2026, 1, 2))
    return text, made, blocks_of(text)


def test_the_barrier_table_cell_by_cell(setup):
    text, made, blocks = make(setup)
    table = rows(blocks["dog"])
    assert table[0][:6] == ["seed", "status", "left rest", "barrier 1 crossed", "barrier 2 crossed",
                            "barrier 3 crossed"]
    assert table[1] == ["11", "ok (120 min)", "10.3 s", "200 s (3.3 min)", "700 s (11.7 min)",
                        "1500 s (25.0 min)", "3", "3", "1 / 1", "40.7 s", "0.6 %", "0.721", "0.493"]
    assert table[2][3:6] == ["100 s (1.7 min)", "968 s (16.1 min)", "never"]
    assert table[3] == ["dog_s13", "missing"] + [""] * 11
    # seed 11 within both windows, seed 12's first crossing too early; seed 12 never third
    assert blocks["dog"].endswith(
        "First two barriers within the original's windows (3-14 min, 10-80 min): 1 of 2 seeds. "
        "Third barrier crossed: 1 of 2 (1 within the first hour). "
        "Mean activity 0.450 (0.400-0.500).\n")


def test_the_paired_speeds_and_their_test(setup):
    _, _, blocks = make(setup)
    table = rows(blocks["speed"])
    assert table[1] == ["none", "6", "3.50 m/s (1.00-6.00)", "1", "", ""]
    # six seeds all faster: the exact two-sided p is 2 / 2^6
    assert table[2] == ["speed", "6", "4.50 m/s (2.00-8.00)", "1.29", "6 / 0", "0.031"]


def test_the_modes_table(setup):
    _, _, blocks = make(setup)
    table = rows(blocks["modes"])
    assert table[0][-1] == "fraction after 0 min (median)"
    # from 10 s on: seed 1 half rest, seed 2 all wave
    assert table[1] == ["rest", "2 of 2", "37.5 % (25.0-50.0 %)", "0 s (0 s-0 s)", "25.0 %"]
    assert table[2] == ["wave", "2 of 2", "62.5 % (50.0-75.0 %)", "452 s (5 s-15.0 min)", "75.0 %"]
    assert rows(blocks["modes"], 1)[1] == ["2.00", "0.50", "1.50", "3.2", "0.00"]


def test_the_text_around_the_blocks_is_kept_and_the_footer_made(setup):
    text, made, blocks = make(setup)
    assert made == ["dog", "speed", "modes"]
    assert ("Claim and reading, kept as they are.\n\n<!-- report: dog -->\n"
            "### Dog, seeds 11-13\n") in text
    assert "<!-- /report -->\n\nBetween the blocks.\n" in text
    assert blocks["footer"] == "Generated on 2026-01-02 by `scripts/results.sh`.\n"


def test_only_makes_the_blocks_of_those_groups(setup):
    text, made, blocks = make(setup, only=("sphere", "sphere_speed"))
    assert made == ["speed"]
    assert blocks["dog"] == "OLD DOG\n" and blocks["modes"] == ""
    assert rows(blocks["speed"])[2][-1] == "0.031"
    assert blocks["footer"].startswith("Generated on 2026-01-02 by `scripts/results.sh --only "
                                       "sphere,sphere_speed`. New: 1 of the 3 tables")


def test_the_checks_of_definitions_and_document(setup):
    out, specs, doc = setup
    definitions = load_definitions(specs / "tables")
    report.check(definitions, doc.read_text(), specs)
    extra = "<!-- report: extra -->\n<!-- /report -->\n"
    with pytest.raises(UsageError, match="block 'extra' has no definition"):
        report.check(definitions, doc.read_text() + extra, specs)
    with pytest.raises(UsageError, match="block 'speed' is not in the document"):
        report.check(definitions, doc.read_text().replace("report: speed", "nothing"), specs)
    (specs / "sphere_speed.toml").unlink()
    with pytest.raises(UsageError, match="no group 'sphere_speed'"):
        report.check(definitions, doc.read_text(), specs)


def test_the_command_line(setup):
    out, specs, doc = setup
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    command = [sys.executable, "-m", "playful.report"]
    p = subprocess.run(command + ["write", str(out), str(doc), "--tables", str(specs / "tables"),
                                  "--bin", "/nonexistent", "--only", "nope"],
                       capture_output=True, text=True, env=env)
    assert p.returncode == 2
    assert p.stderr == "error: --only: no group 'nope' (scripts/results/nope.toml)\n"
    p = subprocess.run(command + ["write", str(out), str(doc), "--tables", str(specs / "tables"),
                                  "--bin", "/nonexistent", "--quick"],
                                                     capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stderr
    assert "| 12 | ok (120 min) | 10.3 s | 100 s (1.7 min)" in doc.read_text()
    assert "by `scripts/results.sh --quick`. Every run was 30 times shorter" in doc.read_text()


def test_the_statistics():
    assert stats.median([3, 1, 2]) == 2 and stats.median([4, 1, 2, 3]) == 2.5
    assert stats.median([]) is None
    assert stats.spread([None, 60.0, 180.0], "min", 60) == "a median 2.0 min (1.0-3.0, 2 seeds)"
    # ranks 1..5, the negative one rank 2: 3 of the 32 sign patterns are as extreme on one side
    assert stats.wilcoxon_p([1, -2, 3, 4, 5]) == pytest.approx(2 * 3 / 32)
    # ties share their mean rank; zeros are dropped
    assert stats.wilcoxon_p([0, 1, -1, 1, 1]) == pytest.approx(2 * 5 / 16)
    assert stats.wilcoxon_p([0, 0]) == 1.0
    assert stats.fmt(None) == "never" and stats.fmt(968.4, "min") == "968 s (16.1 min)"
    assert stats.fmt(0.49312) == "0.493" and stats.fmt(3.0) == "3" and stats.fmt(3) == "3"


def test_the_real_definitions_match_the_document():
    definitions = load_definitions(SOURCE / "scripts" / "results" / "tables")
    report.check(definitions, (SOURCE / "docs" / "results.md").read_text(),
                 SOURCE / "scripts" / "results")
    assert len(definitions) > 50


def sentences(paragraph: str) -> list:
    """A paragraph's sentences: split after . ? or ! where a capital letter follows."""
    return [s for s in re.split(r"(?<=[.?!])\s+(?=[A-Z])", paragraph.strip()) if s]


def test_every_experiment_section_has_its_claim_set_up_tables_and_reading():
    text = (SOURCE / "docs" / "results.md").read_text()
    definitions = load_definitions(SOURCE / "scripts" / "results" / "tables")
    sections = re.split(r"^## ", text, flags=re.M)[1:]
    checked = 0
    for section in sections:
        title = section.splitlines()[0]
        tables = [n for n in re.findall(r"^<!-- report: (\S+) -->$", section, re.M)
                  if definitions[n]["kind"] not in ("mode_pictures", "plots", "steps", "footer")]
        if not tables:
            continue
        paragraphs = [p.replace("\n", " ") for p in re.split(r"\n\s*\n", section)]
        parts = {}
        for key in ("Claim", "Set-up", "Reading"):
            found = [i for i, p in enumerate(paragraphs) if p.startswith(f"**{key}.** ")]
            assert len(found) == 1, f"{title}: {len(found)} paragraphs **{key}.**"
            parts[key] = found[0]
        first_table = next(i for i, p in enumerate(paragraphs) if p.startswith("<!-- report: "))
        assert parts["Claim"] < parts["Set-up"] < first_table < parts["Reading"], title
        set_up = paragraphs[parts["Set-up"]]
        specs = re.findall(r"\]\(\.\./(scripts/results/[\w/]+\.toml)\)", set_up)
        assert specs and all((SOURCE / s).is_file() for s in specs), f"{title}: {specs}"
        reading = paragraphs[parts["Reading"]][len("**Reading.** "):]
        assert len(sentences(reading)) <= 3, f"{title}: {len(sentences(reading))} sentences"
        checked += 1
    assert checked >= 15


def test_the_documents_links_and_anchors_hold():
    text = (SOURCE / "docs" / "results.md").read_text()
    slugs = {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-")
             for h in re.findall(r"^#+ (.+)$", text, re.M)}
    for anchor in re.findall(r"\]\(#([^)]+)\)", text):
        assert anchor in slugs, anchor
    for target in re.findall(r"\]\((?!#|https?:)([^)#]+)", text):
        assert (SOURCE / "docs" / target).exists(), target


def test_the_report_on_a_sweep_that_a_program_ran(bin_dir, tmp_path):
    # two runs of 12 simulated seconds, planned and run by the build's playful-sweep
    specs = tmp_path / "specs"
    (specs / "tables").mkdir(parents=True)
    (specs / "sphere.toml").write_text('program = "sphere"\nsimtime = "12s"\nseeds = "1-2"\n'
                                       'args = ["--no-plots"]\ncheckpoint_every = false\n'
                                       '[grid]\n"reward.kind" = ["none"]\n')
    (specs / "tables" / "t.toml").write_text(
        '[[block]]\nname = "motion"\nkind = "motion"\ntitle = "Sphere"\n'
        'runs = { group = "sphere", seeds = "1-2", grid = { kind = "none" } }\n'
        '[[block]]\nname = "modes"\nkind = "modes"\ntitle = "Modes"\n'
        'runs = { group = "sphere", seeds = "1-2", grid = { kind = "none" } }\n')
    out = tmp_path / "out"
    sweep = [sys.executable, str(bin_dir / "playful-sweep")]
    subprocess.run(sweep + ["plan", str(specs / "sphere.toml"), "--out", str(out / "sphere")],
                   check=True, capture_output=True)
    for row in ("1", "2"):
        subprocess.run(sweep + ["exec", str(out / "sphere"), row], check=True, capture_output=True)
    doc = tmp_path / "results.md"
    doc.write_text("<!-- report: motion -->\n<!-- /report -->\n"
                   "<!-- report: modes -->\n<!-- /report -->\n")
    ctx = Context(bin=bin_dir, doc=doc, scratch=out / "pictures")
    text, made = render(load_definitions(specs / "tables"), doc.read_text(), Data(out), ctx)
    table = rows(blocks_of(text)["motion"])
    s = playful.load_sweep(out / "sphere")
    for line, row in zip(table[1:], s.rows):
        m = s.run(row).metrics
        assert line[:3] == ["sphere_none", row["seed"], "ok (0 min)"]
        assert line[4:6] == [f"{stats.fmt(m['path_length_m'])} m",
                             f"{stats.fmt(m['mean_speed_mps'])} m/s"]
    assert len(table) == 3
    # windows of 5 s: two in 12 s, each a label of the sphere's
    modes = rows(blocks_of(text)["modes"])
    assert {r[0] for r in modes[1:]} >= {"rest", "curve"} and modes[1][1].endswith(" of 2")
