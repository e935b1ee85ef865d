"""Stored studies: a results database and the studies in it, read into pandas."""

from __future__ import annotations

import os
from typing import Dict, Iterator, List, Optional, Sequence

from . import _sssp
from ._results import unit_of

# The columns of a case that are not a variable or a metric, in frame order.
CASE_COLUMNS = ["case_index", "identity", "role", "role_variable", "status", "failure_code"]


def metric_column(metric: str, variables: Sequence[str]) -> str:
    """The frame's column of a metric: its name, or ``metric_<name>`` where a
    variable has that name (payload_lb is both), as the database names it."""
    return f"metric_{metric}" if metric in variables or metric in CASE_COLUMNS else metric


def _frame(chunk: dict, variables: Sequence[str], metrics: Sequence[str]):
    import pandas as pd
    columns = {name: chunk[name] for name in CASE_COLUMNS}
    for k, name in enumerate(variables):
        columns[name] = chunk["variables"][:, k]
    for k, name in enumerate(metrics):
        columns[metric_column(name, variables)] = chunk["metrics"][:, k]
    return pd.DataFrame(columns)


class Study:
    """One stored study of a results database.

    name, mode, status, design_type   as ``sssp study status`` shows them
    variables       the study's variables (columns), in study order
    metrics         every stored metric, in the engine's order
    units           {column: unit} of every variable and metric
    levels          a grid's levels of each variable; base_values the base case's
    """

    def __init__(self, db: os.PathLike, name: str):
        self.db = os.fspath(db)
        header = _sssp.StudyCursor(self.db, name, [], []).header()
        self.name: str = header["name"]
        self.mode: str = header["mode"]
        self.status: str = header["status"]
        self.design_type: str = header["design_type"]
        self.variables: List[str] = list(header["all_variables"])
        self.metrics: List[str] = list(header["all_metrics"])
        self.levels: Dict[str, List[float]] = dict(header["levels"])
        self.base_values: Dict[str, float] = dict(header["base_values"])
        #: The frame's column of each metric (metric_column).
        self.metric_columns: Dict[str, str] = {m: metric_column(m, self.variables)
                                               for m in self.metrics}
        self.units: Dict[str, str] = {c: unit_of(c) for c in self.variables + self.metrics}
        self.units.update({c: self.units[m] for m, c in self.metric_columns.items()})

    def frames(self, chunk: int = 100_000, variables: Optional[Sequence[str]] = None,
               metrics: Optional[Sequence[str]] = None) -> Iterator:
        """The cases as DataFrames of at most ``chunk`` rows each, in case_index
        order, read through one cursor: memory follows a chunk, not the study.
        Columns: case_index, identity, role, role_variable, status,
        failure_code, then the variables and metrics (all, or those named;
        a metric by its metric_columns name). A metric is NaN where the case
        is pending or the engine gave a non-finite number."""
        if chunk < 1:
            raise ValueError("chunk must be at least 1")
        cursor = _sssp.StudyCursor(self.db, self.name, list(variables or []),
                                   list(metrics or []))
        header = cursor.header()
        read_variables, read_metrics = header["variables"], header["metrics"]
        while True:
            part = cursor.next(chunk)
            if part is None:
                return
            yield _frame(part, read_variables, read_metrics)

    def frame(self, variables: Optional[Sequence[str]] = None,
              metrics: Optional[Sequence[str]] = None):
        """Every case as one DataFrame (frames() joined), one row per case."""
        import pandas as pd
        parts = list(self.frames(chunk=100_000, variables=variables, metrics=metrics))
        if not parts:
            return _frame({**{c: [] for c in CASE_COLUMNS},
                           "variables": _empty(len(variables or self.variables)),
                           "metrics": _empty(len(metrics or self.metrics))},
                          list(variables or self.variables), list(metrics or self.metrics))
        return pd.concat(parts, ignore_index=True) if len(parts) > 1 else parts[0]

    def best(self, metric: str, constraints: Sequence[str] = (), n: int = 10,
             maximize: bool = False):
        """``sssp best``: the ``n`` best feasible designs by ``metric`` (least
        first, or greatest with ``maximize``) under constraints such as
        ``"max_q_psf<=650"``, as a DataFrame: case_index, identity, status,
        the variables, the metric, then ``margin <constraint>`` per constraint
        (how far inside it, in the metric's unit). A failed case is never
        feasible. ``frame.attrs["counts"]`` holds the cases, converged,
        failed, pending and feasible counts."""
        import pandas as pd
        table = _sssp.find_best(self.db, self.name, metric, maximize, list(constraints), n)
        columns = (["case_index", "identity", "status"] + table["variables"]
                   + table["objectives"] + [f"margin {c}" for c in table["constraints"]])
        records = [[index, identity, status, *variables, *objectives, *margins]
                   for index, identity, status, variables, objectives, margins in table["rows"]]
        frame = pd.DataFrame(records, columns=columns)
        frame.attrs["counts"] = table["counts"]
        return frame

    def __repr__(self) -> str:
        return (f"<sssp.Study '{self.name}' ({self.mode}, {self.design_type}, {self.status}): "
                f"{len(self.variables)} variables, {len(self.metrics)} metrics>")


def _empty(columns: int):
    import numpy as np
    return np.empty((0, columns))


class Database:
    """A results database (SQLite) opened for reading: ``db.studies`` names its
    studies, ``db[name]`` (or ``db.study()`` when it holds one) gives a Study."""

    def __init__(self, path: os.PathLike):
        self.path = os.fspath(path)
        if not os.path.exists(self.path):
            raise FileNotFoundError(self.path)
        self.studies: List[str] = _sssp.study_names(self.path)

    def study(self, name: str = "") -> Study:
        """The study ``name``; without one, the only study of the database."""
        return Study(self.path, _sssp.resolve_study_name(self.path, name))

    def __getitem__(self, name: str) -> Study:
        return self.study(name)

    def __iter__(self):
        return (self.study(name) for name in self.studies)

    def __len__(self) -> int:
        return len(self.studies)

    def __repr__(self) -> str:
        return f"<sssp.Database '{self.path}': {', '.join(self.studies) or 'no studies'}>"
