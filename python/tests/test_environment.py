"""Simulation: stepping with one's own controller, in the Gymnasium API's shape."""
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import groundhog
from conftest import OFFICE, SHORT, SOURCE


def drive(sim, seed, steps, command):
    observations = []
    obs, _ = sim.reset(seed=seed)
    observations.append(obs)
    rewards = []
    for _ in range(steps):
        obs, reward, terminated, truncated, info = sim.step(command)
        observations.append(obs)
        rewards.append(reward)
    return observations, rewards, info


def same(a, b):
    return all(np.array_equal(np.asarray(a[k]), np.asarray(b[k]), equal_nan=True) for k in a)


def test_the_observation_holds_pose_bumpers_wheel_drop_depth_and_v():
    sim = groundhog.Simulation(groundhog.load_scenario(OFFICE, SHORT), patch_radius=2)
    obs, info = sim.reset(seed=1)
    assert obs["pose"].shape == (3,)
    assert obs["bumpers"].shape == (3,) and obs["bumpers"].dtype == bool
    assert obs["wheel_drop"] in (True, False)
    assert obs["depth"].ndim == 1 and len(obs["depth"]) > 1
    assert obs["v_patch"].shape == (5, 5)
    assert info["clock"] == "07:30:00"


def test_a_step_without_hurt_is_rewarded_plus_zero():
    sim = groundhog.Simulation(groundhog.load_scenario(OFFICE, SHORT))
    sim.reset(seed=1)
    _, reward, _, _, info = sim.step((0.0, 0.0))
    assert info["events"] == []
    assert reward == 0.0 and math.copysign(1.0, reward) == 1.0


def test_a_command_of_another_shape_is_a_type_error():
    sim = groundhog.Simulation(groundhog.load_scenario(OFFICE, SHORT))
    sim.reset(seed=1)
    with pytest.raises(TypeError, match="v .m/s., omega"):
        sim.step((1.0, 2.0, 3.0))


def test_stepping_is_deterministic_for_a_seed():
    s = groundhog.load_scenario(OFFICE, SHORT)
    a, ra, _ = drive(groundhog.Simulation(s), 5, 300, (0.4, 0.3))
    b, rb, _ = drive(groundhog.Simulation(s), 5, 300, (0.4, 0.3))
    assert ra == rb
    assert all(same(x, y) for x, y in zip(a, b))


def test_driving_into_a_wall_is_hurt_and_learned():
    # From the dock straight ahead for a minute: the robot meets the wall, its bumpers close.
    sim = groundhog.Simulation(groundhog.load_scenario(OFFICE, SHORT), episode_s=60.0)
    obs, info = sim.reset(seed=1)
    total, bumps, truncated = 0.0, 0, False
    while not truncated:
        obs, reward, terminated, truncated, info = sim.step((0.5, 0.0))
        assert terminated is False
        total += reward
        bumps += sum(e.startswith("hit_") for e in info["events"])
    assert bumps > 0
    assert total <= -bumps
    assert sim.memory.stored_count > 0
    assert info["time_s"] == 27060.0


def test_reset_keeps_the_memory_only_when_asked():
    sim = groundhog.Simulation(groundhog.load_scenario(OFFICE, SHORT), episode_s=30.0)
    drive(sim, 1, 1800, (0.5, 0.0))
    learned = sim.memory.stored_count
    assert learned > 0
    sim.reset(seed=1, keep_memory=True)
    assert sim.memory.stored_count == learned
    sim.reset(seed=1)
    assert sim.memory.stored_count == 0


def test_own_controller_example_keeps_out_of_the_corner_it_learned(tmp_path):
    """docs/python.md: the example's first episode is hit once, the second nine times in the corner it turns
    away from, and the third and fourth, remembering, not at all."""
    script = SOURCE / "examples" / "python" / "own_controller.py"
    env = dict(os.environ, MPLCONFIGDIR=str(tmp_path / "mpl"))
    printed = subprocess.run([sys.executable, str(script), "--out", str(tmp_path)], env=env, check=True,
                             capture_output=True, text=True).stdout
    returns = [int(line.split("return ")[1].split()[0]) for line in printed.splitlines() if "return" in line]
    assert returns == [-1, -9, 0, 0]
    assert (tmp_path / "own_controller.png").stat().st_size > 0


def test_a_patch_radius_that_is_not_whole_is_refused():
    s = groundhog.load_scenario(OFFICE, SHORT)
    with pytest.raises(TypeError, match="patch_radius is a whole number of cells, not 2.7"):
        groundhog.Simulation(s, patch_radius=2.7)
    assert groundhog.Simulation(s, patch_radius=np.int64(2)).reset(seed=1)[0]["v_patch"].shape == (5, 5)


def test_a_seed_beyond_a_scenario_s_is_refused_as_a_run_refuses_it():
    sim = groundhog.Simulation(groundhog.load_scenario(OFFICE, SHORT))
    with pytest.raises(ValueError, match="seed must be in 0..9223372036854775807, not 9223372036854775808"):
        sim.reset(seed=2**63)
    assert sim.reset(seed=2**63 - 1)[1]["seed"] == 2**63 - 1
