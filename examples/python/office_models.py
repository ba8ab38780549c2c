#!/usr/bin/env python3
"""The office week with two learning models: bumps per day, and the noon V-map each learned.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/office_models.py [--days N] [--out DIR]
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt
import numpy as np

import groundhog

ROOT = pathlib.Path(__file__).resolve().parents[2]

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--days", type=int, default=10, help="simulated weekdays (default 10: two weeks)")
parser.add_argument("--seed", type=int, default=1)
parser.add_argument("--out", default="out/python_examples", help="where the pictures go")
args = parser.parse_args()
out = pathlib.Path(args.out)
out.mkdir(parents=True, exist_ok=True)

models = {"rescorla_wagner": {}, "rw_compound": {}}
results = {}
for model, settings in models.items():
    scenario = groundhog.load_scenario(ROOT / "scenarios" / "office_week.yaml",
                                       dict(settings, **{"learning.model": model, "pictures.vmaps": "none"}))
    results[model] = groundhog.run(scenario, days=args.days, seed=args.seed, frames=False)
    days = results[model].days
    print(f"{model}: {days['bumps'].sum()} bumps over {len(days)} days, "
          f"{results[model].memory.stored_count} cells remembered")

fig, ax = plt.subplots(figsize=(6, 3.5))
for model, result in results.items():
    ax.plot(result.days["day"], result.days["bumps"], marker="o", label=model)
ax.set_xlabel("simulated weekday")
ax.set_ylabel("bumps")
ax.set_title(f"office_week, seed {args.seed}")
ax.legend()
fig.tight_layout()
fig.savefig(out / "bumps_per_day.png", dpi=100)

fig, axes = plt.subplots(1, 2, figsize=(11, 3.2))
for ax, (model, result) in zip(axes, results.items()):
    memory = result.memory
    grid = memory.grid
    # The thesis's rule keeps a layer per hour; the compound model answers with its cost map of the moment.
    noon = memory.layer(12) if memory.model == "rescorla_wagner" else memory.cost_map("Fri", 12.0, day=args.days)
    extent = [grid["origin_x"], grid["origin_x"] + grid["cols"] * grid["cell_size_m"],
              grid["origin_y"], grid["origin_y"] + grid["rows"] * grid["cell_size_m"]]
    cmap = matplotlib.colormaps["magma_r"].copy()
    cmap.set_bad("#f4f4f4")  # cells of no V
    image = ax.imshow(np.ma.masked_equal(noon, 0.0), origin="lower", extent=extent, cmap=cmap, vmin=0, vmax=100)
    ax.set_title(f"{model}: V at noon, day {len(result.days)}", fontsize=10)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
fig.colorbar(image, ax=axes, label="V")
fig.savefig(out / "noon_v_maps.png", dpi=100)
print(f"pictures in {out}")
