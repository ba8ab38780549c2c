#!/usr/bin/env python3
"""A hand-written controller driving groundhog.Simulation step by step: wander, turn away from what the
depth camera sees near and from cells of high V ahead, back off a closed bumper.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/own_controller.py [--episodes N] [--out DIR]
"""
import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import groundhog

ROOT = pathlib.Path(__file__).resolve().parents[2]

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--episodes", type=int, default=4, help="episodes, the memory carried from one to the next")
parser.add_argument("--episode-s", type=float, default=300.0, help="simulated seconds an episode")
parser.add_argument("--out", default="out/python_examples")
args = parser.parse_args()
out = pathlib.Path(args.out)
out.mkdir(parents=True, exist_ok=True)


def controller(obs, backing):
    """(v [m/s], omega [rad/s]) and how many steps to keep backing off."""
    if backing > 0:
        return (-0.15, 1.2), backing - 1
    if obs["bumpers"].any():
        return (-0.15, 1.2), 45  # 0.75 s back and round
    depth = obs["depth"]
    near = np.nan_to_num(depth, nan=0.0, posinf=10.0)
    half = len(near) // 2
    right, left = near[:half].min(), near[half:].min()  # rays run from the right edge to the left
    # The patch is the world's way up (rows of y, columns of x): the cells ahead lie along the heading.
    patch, heading = obs["v_patch"], obs["pose"][2]
    r, c = patch.shape[0] // 2, patch.shape[1] // 2
    ahead = max(patch[r + round(k * math.sin(heading)), c + round(k * math.cos(heading))] for k in (1, 2))
    if ahead > 20.0:
        return (0.0, 1.2), 0  # a place that hurt: turn on the spot until it is no longer ahead
    if min(left, right) < 0.7:
        return (0.1, 1.0 if left > right else -1.0), 0
    return (0.4, 0.0), 0


scenario = groundhog.load_scenario(ROOT / "scenarios" / "office_week.yaml")
sim = groundhog.Simulation(scenario, episode_s=args.episode_s)
returns, paths = [], []
for episode in range(args.episodes):
    obs, info = sim.reset(seed=episode + 1, keep_memory=episode > 0)
    total, backing, path, truncated = 0.0, 0, [], False
    while not truncated:
        command, backing = controller(obs, backing)
        obs, reward, terminated, truncated, info = sim.step(command)
        total += reward
        path.append(info["true_pose"][:2].copy())
    returns.append(total)
    paths.append(np.array(path))
    print(f"episode {episode + 1}: return {total:.0f} (minus the hurt), {sim.memory.stored_count} cells remembered")

fig, (a, b) = plt.subplots(1, 2, figsize=(11, 3.5), gridspec_kw={"width_ratios": [2, 1]})
for k, path in enumerate(paths):
    a.plot(path[:, 0], path[:, 1], lw=0.8, label=f"episode {k + 1}")
a.set_aspect("equal")
a.set_xlabel("x [m]")
a.set_ylabel("y [m]")
a.set_title("the robot's path, office_week's depot")
a.legend(fontsize=7)
b.bar(range(1, len(returns) + 1), returns)
b.set_xlabel("episode")
b.set_ylabel("return (minus the hurt)")
fig.tight_layout()
fig.savefig(out / "own_controller.png", dpi=100)
print(f"picture in {out}")
