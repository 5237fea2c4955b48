"""passage: weather routing for ships, from Python.

The same planner as ``passage-cli``, returning the same JSON documents as
Python objects (dict, list, str, int, float, bool, None; a number is the
very double the CLI writes).

    import passage
    plan = passage.plan(passage.preset("paper"))        # passage-cli plan --json
    plan["results"][0]["fuel_t"]

Bad input raises passage.InputError (a ValueError) with passage-cli's
message (the CLI's exit status 2). A strategy that finds no route is a
result, not an error, as in the CLI (whose exit status 3 says that some
result has "feasible": false): see passage.infeasible(plan).

The solves run without the GIL, and Ctrl-C (KeyboardInterrupt) stops them.
"""

import json as _json
import os as _os

from ._passage import InputError
from . import _passage

__all__ = ["plan", "evaluate", "Passage", "preset", "infeasible", "InputError"]


def _settings_list(settings):
    """--set KEY=VALUE texts from a dict {key: value} or a list of "key=value"."""
    if settings is None:
        return []
    if isinstance(settings, dict):
        return [f"{key}={value if isinstance(value, str) else _json.dumps(value)}" for key, value in settings.items()]
    return [str(s) for s in settings]


def _voyage_args(voyage, preset, strategies, settings, eta_curve, base_dir, where):
    settings = _settings_list(settings)
    if eta_curve is not None:
        from_h, to_h, step_h = eta_curve
        settings += [f"eta_curve.from_h={float(from_h)!r}", f"eta_curve.to_h={float(to_h)!r}",
                     f"eta_curve.step_h={float(step_h)!r}"]
    if isinstance(strategies, str):
        strategies = [strategies]
    return dict(voyage=voyage, preset=preset or "", strategies=list(strategies or []), settings=settings,
                base_dir=_os.fspath(base_dir) if base_dir is not None else "", where=where)


def plan(voyage=None, *, preset=None, strategies=None, settings=None, eta_curve=None, base_dir=None,
         where="voyage"):
    """The plan of a voyage: what ``passage-cli plan --json`` writes.

    voyage: a voyage document (dict), a voyage file's path, or None for
    ``preset`` (default "paper"). strategies: names, as --strategy.
    settings: {"grid.stages": 80} or ["grid.stages=80"], as --set.
    eta_curve: (from_h, to_h, step_h), as --eta-curve. base_dir: the folder
    a dict's relative data paths are read from (default: the working
    folder; a file's are read from its own folder). where: how messages
    name a dict.
    """
    return _passage.plan(**_voyage_args(voyage, preset, strategies, settings, eta_curve, base_dir, where))


def evaluate(route, voyage=None, *, strategy="variable-rpm", rpm=None, speed_kn=None, preset=None, settings=None,
             base_dir=None, where="voyage"):
    """A route planned elsewhere sailed through the voyage's ship and sea:
    what ``passage-cli evaluate ROUTE --json`` writes.

    route: a route file's path (RTZ, GPX, GeoJSON, CSV) or a list of
    waypoints, each (lat, lon) or {"lat": ..., "lon": ..., "name": ...}.
    strategy: "variable-rpm" (default), "fixed-rpm" with rpm=, or
    "fixed-speed" with speed_kn=. The rest as in plan().
    """
    args = _voyage_args(voyage, preset, None, settings, None, base_dir, where)
    return _passage.evaluate(route, strategy=strategy, rpm=float(rpm or 0.0), speed_kn=float(speed_kn or 0.0),
                             **args)


class Passage:
    """A voyage prepared once (environment, land, grid, route graphs) and
    solved as often as wanted: other strategies, time limits, departures.
    Immutable; safe to share between threads."""

    def __init__(self, voyage=None, *, preset=None, strategies=None, settings=None, eta_curve=None, base_dir=None,
                 where="voyage", _prepared=None):
        self._prepared = _prepared or _passage.Passage(
            **_voyage_args(voyage, preset, strategies, settings, eta_curve, base_dir, where))

    def solve(self, strategies=None, time_limit_h=None):
        """The plan (as passage.plan returns it) of ``strategies`` (names;
        the voyage's when None) within ``time_limit_h`` hours (the voyage's
        when None)."""
        if isinstance(strategies, str):
            strategies = [strategies]
        return self._prepared.solve(strategies, time_limit_h)

    def with_departure(self, iso):
        """The same passage departing at ``iso`` (ISO 8601, e.g.
        "2026-06-01T00:00:00Z"); the grid and the forecast already read are
        shared."""
        return Passage(_prepared=self._prepared.with_departure(iso))

    @property
    def voyage(self):
        """The effective voyage document (dict)."""
        return self._prepared.voyage


def preset(name="paper"):
    """A built-in voyage document ("paper", "paper-smooth"), as
    ``passage-cli preset NAME`` prints it."""
    return _passage.preset(name)


def infeasible(plan_document):
    """The "name: reason" of every result that found no route: what
    passage-cli prints before it exits with status 3; empty when all did."""
    return [f"{r.get('strategy')}: {r.get('reason')}"
            for r in plan_document.get("results", []) if not r.get("feasible", True)]
