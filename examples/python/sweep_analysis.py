"""A sweep analysed with pandas and matplotlib (docs/python.md): the dog at the barriers for 10
simulated minutes at three learning rates of the controller, brain.homeokinesis.epsC, on six seeds
(examples/sweeps/dog_epsc.toml).

    build/bin/playful-sweep run examples/sweeps/dog_epsc.toml --out out/dog_epsc --jobs 2
    build/bin/playful-sweep collect out/dog_epsc
    python3 examples/python/sweep_analysis.py out/dog_epsc docs/images/python/dog_epsc.png
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import playful

folder, figure = Path(sys.argv[1]), Path(sys.argv[2])

# one row per run: the plan (runs.tsv: each run's folder, relative to the sweep folder) joined
# to the collected metrics
plan = pd.read_csv(folder / "runs.tsv", sep="\t")
sweep = pd.read_csv(folder / "sweep.csv").merge(plan[["id", "out"]], on="id")
sweep = sweep[sweep["status"] == "ok"].rename(columns={"brain.homeokinesis.epsC": "epsC"})

# the metrics by setting: medians over the seeds
table = sweep.groupby("epsC").agg(
    runs=("seed", "size"),
    left_rest_s=("metrics.left_rest_s", "median"),
    path_length_m=("metrics.path_length_m", "median"),
    crossed_1st=("metrics.barrier_crossed_s.0", "count"),
    crossed_2nd=("metrics.barrier_crossed_s.1", "count"),
)
print(table.to_string(float_format="{:.1f}".format))

# every run's series: how far out the trunk is in the squares of barriers, max(|x|, |y|)
series = []
for run in sweep.itertuples():
    s = playful.load_run(folder / run.out).series[["t", "body_x", "body_y"]]
    s = s.assign(out_m=np.maximum(s.body_x.abs(), s.body_y.abs()), epsC=run.epsC, seed=run.seed)
    series.append(s)
series = pd.concat(series)
rings = playful.load_run(sweep.out.iloc[0]).summary["arena_rings"]

fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [2, 1]})
colours = dict(zip(sorted(series.epsC.unique()), ["tab:blue", "tab:orange", "tab:green"]))
for (value, seed), run in series.groupby(["epsC", "seed"]):
    left.plot(run.t / 60, run.out_m, color=colours[value], alpha=0.25, lw=0.8)
for value, runs in series.groupby("epsC"):
    median = runs.groupby("t").out_m.median()
    left.plot(median.index / 60, median, color=colours[value], lw=2.2, label=f"epsC = {value:g}")
for ring in rings:
    if ring["barrier"]:
        left.axhline(ring["half_size"], color="grey", ls="--", lw=0.8)
left.set(xlabel="simulated time (min)", ylabel="max(|x|, |y|) of the trunk (m)",
         title="how far out the dog is (dashed: the barriers)")
left.legend(loc="upper left")

# when it left rest, by setting: each seed a dot, the median a bar
for i, (value, runs) in enumerate(sweep.groupby("epsC")):
    y = runs["metrics.left_rest_s"]
    right.scatter(np.full(len(y), i) + np.linspace(-0.12, 0.12, len(y)), y,
                  color=colours[value], zorder=3)
    right.hlines(y.median(), i - 0.3, i + 0.3, color="black", lw=2)
right.set(xticks=range(len(colours)), xticklabels=[f"{v:g}" for v in colours],
          xlabel="brain.homeokinesis.epsC", ylabel="left rest after (s)", title="leaving rest")
right.set_ylim(bottom=0)
fig.tight_layout()
figure.parent.mkdir(parents=True, exist_ok=True)
fig.savefig(figure, dpi=110)
print(f"figure: {figure}")
