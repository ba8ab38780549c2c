"""groundhog: a mobile robot that learns by classical conditioning where and when it gets hurt.

The library the command-line tool uses, from Python (docs/python.md):

    import groundhog
    s = groundhog.load_scenario("scenarios/office_week.yaml", overrides={"run.days": 2})
    result = groundhog.run(s, seed=3)
    result.days["bumps"]                 # a numpy structured array (a DataFrame with pandas)
    result.memory.layer(12)              # V of the noon layer, rows x cols

    sim = groundhog.Simulation(s)
    obs, info = sim.reset(seed=1)
    obs, reward, terminated, truncated, info = sim.step((0.3, 0.0))
"""

import json as _json
import operator as _operator

import numpy as _np

from . import _groundhog
from ._groundhog import InputError, Memory, Scenario

__all__ = ["InputError", "Memory", "Scenario", "Result", "Simulation", "load_scenario", "load_memory", "run",
           "gym_env"]

try:
    import pandas as _pandas
except ImportError:  # numpy structured arrays then
    _pandas = None


def _plain(value):
    """numpy's scalars and arrays as Python's own values, for JSON."""
    if isinstance(value, _np.ndarray):
        return value.tolist()
    if isinstance(value, _np.generic):
        return value.item()
    raise TypeError(f"an override's value must be a number, a text, a bool, a list or a mapping, not {value!r}")


def _yaml_text(value):
    """A Python value as the YAML text an override takes; numpy's numbers and arrays as Python's."""
    value = _plain(value) if isinstance(value, (_np.ndarray, _np.generic)) else value
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    # Texts quoted ("a: b" stays a text), lists and mappings: JSON is YAML.
    return _json.dumps(value, default=_plain)


def _override_texts(overrides):
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{key}={_yaml_text(value)}" for key, value in overrides.items()]
    if isinstance(overrides, (str, bytes)) or not all(isinstance(text, str) for text in overrides):
        raise TypeError("overrides: a mapping {key: value} or a list of 'KEY=VALUE' texts")
    return list(overrides)


def load_scenario(path, overrides=None):
    """Reads and checks a scenario file (docs/scenarios.md).

    overrides: {"conditioning.alpha": 0.5, ...} or ["conditioning.alpha=0.5", ...], as --set takes them.
    Bad input raises groundhog.InputError (a ValueError) with .file, .line, .column, .key and .reason.
    """
    return _groundhog._load_scenario(str(path), _override_texts(overrides))


def load_memory(path, scenario):
    """A memory file (memory.txt of a run, or one saved with Memory.save) for the scenario's model."""
    return _groundhog._load_memory(str(path), scenario)


# The columns that hold texts and numbers with a fraction; every other column holds whole numbers.
_TEXT = {"weekday", "clock", "start", "end", "place", "status", "event", "kind", "tick_clock"}
_REAL = {"distance_m", "mean_errand_s", "path_over_shortest", "duration_s", "shortest_m", "second", "robot_x",
         "robot_y", "robot_theta_deg", "event_x", "event_y", "v_before", "v_after"}


def _table(columns, frames):
    names = list(columns)
    arrays = [_np.array(columns[name], dtype=str if name in _TEXT else _np.float64 if name in _REAL else _np.int64)
              for name in names]
    if frames and _pandas is not None:
        return _pandas.DataFrame(dict(zip(names, arrays)))
    return _np.rec.fromarrays(arrays, names=names)


class Result:
    """What a run did: its days, errands, events and updates as days.csv, errands.csv, events.csv and
    updates.csv have them (docs/outputs.md), in full precision, and the memory it learned."""

    def __init__(self, raw, frames):
        self.days = _table(raw["days"], frames)
        self.errands = _table(raw["errands"], frames)
        self.events = _table(raw["events"], frames)
        self.updates = _table(raw["updates"], frames)
        self.memory = raw["memory"]
        self.scenario = raw["scenario"]
        self.exit_code = raw["exit_code"]

    def __repr__(self):
        return (f"<groundhog.Result of {self.scenario.name}: {len(self.days)} days, {len(self.events)} events, "
                f"{len(self.updates)} updates>")


def run(scenario, days=None, seed=None, out=None, memory=None, frames=True):
    """Runs the scenario's weekdays, as `groundhog run` does, without Python's GIL.

    The scenario is run as it was read, whatever its file holds now. days, seed: override run.days and
    seed. out: a folder to write every output file into, as `groundhog run --out` writes them (None:
    nothing is written). memory: a Memory to continue from, as --memory-in does (the calendar starts where
    the scenario says). frames: pandas DataFrames when pandas is importable, else numpy structured arrays.
    """
    raw = _groundhog._run(scenario, days, seed, None if out is None else str(out), memory)
    return Result(raw, frames)


class Simulation:
    """One simulated robot driven by your own controller, step by step, learning as a run does.

    The Gymnasium API's shape: reset(seed) -> (observation, info); step((v, omega)) -> (observation, reward,
    terminated, truncated, info). The command is the forward speed [m/s] and turn rate [rad/s]; a step is
    the scenario's physics step (1/60 s). The reward is minus the hurt of the step: the bumps, dangers and
    "something approaches me" events it raised. Nothing ends an episode (terminated is always False); it is
    truncated after episode_s simulated seconds. The observation is a dict: pose (x [m], y [m], theta
    [rad], as the odometry believes), bumpers (left, front, right), wheel_drop, depth (the last scan's
    ranges [m], inf beyond reach, NaN nearer than the sensor sees) and v_patch (V of the cost map of this
    moment, (2 patch_radius + 1) cells square, centred on the robot's cell, rows of y and columns of x).
    """

    def __init__(self, scenario, episode_s=600.0, patch_radius=3):
        try:
            cells = _operator.index(patch_radius)  # a whole number: 2.7 is refused, not cut to 2
        except TypeError:
            raise TypeError(f"patch_radius is a whole number of cells, not {patch_radius!r}") from None
        self._env = _groundhog._Environment(scenario, float(episode_s), cells)

    def reset(self, seed=None, keep_memory=False):
        """A new episode from the scenario's start; keep_memory carries what was learned over."""
        return self._env.reset(seed, keep_memory)

    def step(self, command):
        """command: (v [m/s], omega [rad/s]), shaped by the robot's drive limits as in a run."""
        try:
            v, omega = (float(x) for x in command)
        except (TypeError, ValueError):
            raise TypeError(f"a command is (v [m/s], omega [rad/s]), not {command!r}") from None
        return self._env.step(v, omega)

    @property
    def memory(self):
        """A copy of what has been learned so far."""
        return self._env.memory()


def gym_env(scenario, **options):
    """A gymnasium.Env around Simulation, when gymnasium is importable (it is not a Debian 12 package)."""
    import gymnasium
    from gymnasium import spaces

    class GroundhogEnv(gymnasium.Env):
        metadata = {"render_modes": []}

        def __init__(self):
            self._sim = Simulation(scenario, **options)
            first, _ = self._sim.reset()
            self.action_space = spaces.Box(low=_np.array([-1.0, -3.0]), high=_np.array([1.0, 3.0]),
                                           dtype=_np.float64)
            self.observation_space = spaces.Dict({
                "pose": spaces.Box(-_np.inf, _np.inf, (3,), _np.float64),
                "bumpers": spaces.MultiBinary(3),
                "wheel_drop": spaces.Discrete(2),
                "depth": spaces.Box(0.0, _np.inf, first["depth"].shape, _np.float64),
                "v_patch": spaces.Box(0.0, _np.inf, first["v_patch"].shape, _np.float64),
            })

        def reset(self, *, seed=None, options=None):
            super().reset(seed=seed)
            return self._sim.reset(seed=seed)

        def step(self, action):
            return self._sim.step(action)

    return GroundhogEnv()
