"""mmbench from Python: scenarios, runs, ablations, sweeps and controllers written in Python.

The API and the controller contract: docs/python.md.
"""

import json
import os
import warnings

from . import _mmbench
from ._mmbench import InputError, controller_ids, load_plugin

__all__ = ["InputError", "NullMetricWarning", "Controller", "Scenario", "Run", "Environment",
           "ScenarioController", "load_scenario", "run", "ablation", "sweep", "read_summary",
           "register_controller", "load_plugin", "controller_ids"]


class NullMetricWarning(UserWarning):
    """A metric window that the run ends before or records too little of: its metrics are None
    (null in metrics.json), as `mmbench run` warns."""


def _warn_windows(raw):
    for w in raw["warnings"]:
        warnings.warn(w, NullMetricWarning, stacklevel=3)


def _value(v):
    """A Python value as --set takes it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    return str(v)


def _sets(overrides):
    """--set strings from a list of "key=value" strings and/or a dict {key: value}."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{k}={_value(v)}" for k, v in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    out = []
    for o in overrides:
        out += _sets(o) if isinstance(o, dict) else [o]
    return out


class Scenario:
    """A scenario file with its overrides, checked when made (InputError: file:line:key)."""

    def __init__(self, path, overrides=None):
        self.path = os.fspath(path)
        self.overrides = _sets(overrides)
        self.yaml = _mmbench.resolved_yaml(self.path, self.overrides, "", None)


def load_scenario(path, overrides=None):
    return Scenario(path, overrides)


class Run:
    """One run: metrics (the content of metrics.json), status, and the time series."""

    def __init__(self, raw):
        self.metrics = json.loads(raw["metrics_json"])
        self.status = raw["status"]  # {"state": ok|degraded|diverged|failed, "time", "reason"}
        self.columns = list(raw["columns"])
        self.array = raw["data"]  # rows x columns (docs/timeseries.md)
        self.physics_steps = raw["physics_steps"]
        self.control_ticks = raw["control_ticks"]
        self.wall_seconds = raw["wall_seconds"]
        self.scenario_yaml = raw["scenario_yaml"]

    @property
    def ok(self):
        return self.status["state"] == "ok"

    @property
    def timeseries(self):
        """A pandas DataFrame when pandas is importable, else a dict of numpy columns."""
        try:
            import pandas
        except ImportError:
            return {c: self.array[:, i] for i, c in enumerate(self.columns)}
        return pandas.DataFrame(self.array, columns=self.columns)


def run(scenario, controller=None, seed=None, overrides=None, time_limit=None):
    """Runs a scenario (a Scenario or a path) as `mmbench run` does, without writing files.
    time_limit: seconds of wall-clock time after which the run ends failed, naming the limit."""
    if not isinstance(scenario, Scenario):
        scenario = Scenario(scenario)
    sets = scenario.overrides + _sets(overrides)
    raw = _mmbench.run(scenario.path, sets, controller or "", seed, time_limit)
    _warn_windows(raw)
    return Run(raw)


def _scenario_args(scenario, controller, seed, overrides):
    if not isinstance(scenario, Scenario):
        scenario = Scenario(scenario)
    return scenario.path, scenario.overrides + _sets(overrides), controller or "", seed


class Environment:
    """One episode of a scenario stepped at the control rate, Gymnasium's way (docs/python.md):
    reset(seed=None) -> (observation, info); step(torques) -> (observation, reward, terminated,
    truncated, info), the action the arm's joint torques (N m) held to the next control tick.
    result() is the episode so far as run() returns it (metrics, status, time series)."""

    def __init__(self, scenario, controller=None, seed=None, overrides=None):
        self._env = _mmbench._Environment(*_scenario_args(scenario, controller, seed, overrides))

    def reset(self, seed=None, options=None):
        return self._env.reset(seed)

    def step(self, action):
        return self._env.step(action)

    def result(self):
        raw = self._env.result()
        _warn_windows(raw)
        return Run(raw)


class ScenarioController:
    """The scenario's own controller (control.controller, or `controller`: C1, C4, ...),
    configured as a run configures it, computing torques from an Environment's observations:
    reset(info["reset_state"]) after Environment.reset, then torques(observation) each step."""

    def __init__(self, scenario, controller=None, seed=None, overrides=None):
        self._c = _mmbench._ScenarioController(*_scenario_args(scenario, controller, seed,
                                                               overrides))

    def reset(self, state):
        self._c.reset(state)

    def torques(self, observation):
        return self._c.torques(observation)


def read_summary(folder):
    """The summary.json of an ablation or a sweep folder, as a dict."""
    with open(os.path.join(os.fspath(folder), "summary.json")) as f:
        return json.load(f)


def ablation(scenarios=(), controllers=("C1", "C2", "C3", "C4"), seeds=10, out="out/ablation",
             jobs=0, force=False, timeseries="first", overrides=None, baselines=(),
             time_limit=None):
    """`mmbench ablation` (same folder, same numbers); progress on stderr. Returns the summary.
    time_limit: each run's, as `--time-limit`."""
    out = os.fspath(out)
    _mmbench.ablation([os.fspath(s) for s in scenarios], list(controllers), seeds, jobs, out, force,
                      timeseries, _sets(overrides), list(baselines), time_limit)
    return read_summary(out)


def sweep(file, out, jobs=0, shard="1/1", force=False, time_limit=None):
    """`mmbench sweep`; progress on stderr. Returns the run counts and the summary.
    time_limit: each run's, as `--time-limit`."""
    out = os.fspath(out)
    report = _mmbench.sweep(os.fspath(file), out, jobs, shard, force, time_limit)
    report["summary"] = read_summary(out)
    return report


class Controller:
    """The contract of a Python controller (docs/python.md); deriving from it is optional."""

    def configure(self, context):
        """Once per run: context.params (the section's values), dof, period, torque_limit, ..."""

    def reset(self, state):
        """With the first measured state."""

    def update(self, state, reference, model):
        """Every control tick: returns the dof joint torques."""
        raise NotImplementedError


def register_controller(id, cls, section=None, params=None, help=""):
    """Registers the controller `id`: every run makes it as `cls()`. `params` (defaults, their
    types the fields' types: float, int, bool, str, list of floats) become the scenario's section
    `section` (default: `id`); configure sees them as context.params."""
    params = dict(params or {})
    if section is None:
        section = id if params else ""
    _mmbench.register_controller(id, cls, section, params, help or f"Python controller {id}")
