"""What the engine gives back: a synthesis result and a flight."""

from __future__ import annotations

import functools
from typing import Dict, List

import numpy as np

from . import _sssp


@functools.lru_cache(maxsize=None)
def unit_of(name: str) -> str:
    """The unit of a metric, study column or parameter: ``"glow_lb"`` -> ``"lb"``,
    ``"orbiter.C(103)"`` -> ``"lb"``, ``"liftoff_tw"`` -> ``"-"`` (dimensionless);
    ``""`` when none is known."""
    return _sssp.unit_of(name)


class Result:
    """One synthesis, as ``sssp run --json`` reports it.

    status          "converged" or "failed"
    failure_code    "" when converged, else e.g. "synthesis_not_converged"
    message         what a person needs to act on a failure
    notes           the case's messages and where it parts from the original
    metrics         {name: value}: every summary-sheet quantity (empty when the
                    case failed before a vehicle was sized)
    units           {name: unit} of the metrics
    passes          one dict per synthesis pass (pass, mu_sized, mu_flown,
                    tolerance, glow_lb, sizings, trajectories)
    """

    __slots__ = ("title", "status", "failure_code", "message", "notes", "metrics", "passes",
                 "rhs_evaluations", "integration_steps")

    def __init__(self, raw: dict):
        for key in self.__slots__:
            setattr(self, key, raw[key])

    @property
    def converged(self) -> bool:
        return self.status == "converged"

    @property
    def units(self) -> Dict[str, str]:
        return {name: unit_of(name) for name in self.metrics}

    def passes_frame(self):
        """The pass history as a pandas DataFrame, one row per pass."""
        import pandas as pd
        return pd.DataFrame(self.passes, columns=["pass", "mu_sized", "mu_flown", "tolerance",
                                                  "glow_lb", "sizings", "trajectories"])

    def __getitem__(self, metric: str) -> float:
        return self.metrics[metric]

    def __repr__(self) -> str:
        if self.converged:
            glow = self.metrics.get("glow_lb")
            return (f"<sssp.Result '{self.title}': converged in {len(self.passes)} passes"
                    + (f", GLOW {glow:,.0f} lb>" if glow is not None else ">"))
        return f"<sssp.Result '{self.title}': failed ({self.failure_code}): {self.message}>"


_POINTS = np.array(["start", "step", "end"])


@functools.lru_cache(maxsize=1)
def _outputs():
    return _sssp.output_parameters()


class Flight:
    """A trajectory flown alone (``sssp trajectory``).

    status, failure_code, message   as for a Result
    blocks          one dict per active GIS block (block, result, trajectories, message)
    history         every printed point as a NumPy structured array: fields
                    ``section``, ``point`` ("start", "step", "end") and every
                    output parameter by its name (``time_s``, ``altitude_ft``, ...)
    units           {field: unit} of the history's output fields
    """

    def __init__(self, raw: dict):
        self.title = raw["title"]
        self.status = raw["status"]
        self.failure_code = raw["failure_code"]
        self.message = raw["message"]
        self.blocks: List[dict] = raw["blocks"]
        self.sections_flown = raw["sections_flown"]
        self.t_end_s = raw["t_end_s"]
        self.max_q_psf = raw["max_q_psf"]
        self.integration_steps = raw["integration_steps"]
        self.rhs_evaluations = raw["rhs_evaluations"]
        outputs = _outputs()
        values = raw["values"]
        dtype = [("section", "i4"), ("point", "U5")] + [(name, "f8") for _, name, _, _ in outputs]
        history = np.empty(len(raw["sections"]), dtype=dtype)
        history["section"] = raw["sections"]
        history["point"] = _POINTS[raw["points"]]
        for k, (_, name, _, _) in enumerate(outputs):
            history[name] = values[:, k]
        self.history = history
        self.units = {name: unit for _, name, unit, _ in outputs}

    @property
    def converged(self) -> bool:
        return self.status == "converged"

    def frame(self):
        """The time history as a pandas DataFrame, one row per printed point."""
        import pandas as pd
        return pd.DataFrame(self.history)

    def __repr__(self) -> str:
        state = ("flew" if self.converged else f"failed ({self.failure_code}),")
        return (f"<sssp.Flight '{self.title}': {state} {self.sections_flown} sections, "
                f"{len(self.history)} points>")
