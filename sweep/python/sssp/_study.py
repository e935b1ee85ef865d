"""Stored studies: a results database and the studies in it, read into pandas."""

from __future__ import annotations

import json
import numbers
import os
from typing import Dict, Iterator, List, Mapping, Optional, Sequence, Union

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

    def sensitivity(self, metrics: Optional[Sequence[str]] = None, *, tolerance: float = 0.05,
                    bootstrap: int = 1000, confidence: float = 0.95, bootstrap_seed: int = 1):
        """``sssp sensitivity`` (nothing is stored back, as with ``--no-store``):
        one row per metric and variable, metric-major, for ``metrics`` (all
        when None).

        A one_at_a_time study gives its central differences: metric,
        variable, base_value, step, base_metric, derivative, elasticity,
        forward, backward, second_derivative and flag ("" when clean,
        "nonlinear" beyond ``tolerance``, "minus_failed", ...). A sampled
        design (latin_hypercube, sobol, saltelli) gives metric, variable, n
        (the converged cases behind the measures), pearson, spearman, src,
        prcc and r2; a saltelli study also groups and the Sobol first_order
        and total indices with their bootstrap interval (``_low``, ``_high``).
        NaN where the CLI prints nothing. ``frame.attrs``: study, design,
        units ({name: unit} of the metrics and variables), and tolerance and
        base_status (one_at_a_time) or bootstrap (saltelli)."""
        import pandas as pd
        doc = self._sensitivity_document(metrics, None, tolerance, bootstrap, confidence,
                                         bootstrap_seed)
        if "measures" in doc:
            frame = pd.DataFrame([_measure_record(m) for m in doc["measures"]],
                                 columns=_measure_columns(doc["design"]))
            frame.attrs.update(study=doc["study"], design=doc["design"])
            if "bootstrap" in doc:
                frame.attrs["bootstrap"] = doc["bootstrap"]
        else:
            frame = pd.DataFrame(doc["sensitivities"], columns=SENSITIVITY_COLUMNS)
            frame.attrs.update(study=doc["study"], design=self.design_type,
                               tolerance=doc["tolerance"], base_status=doc["base_status"])
        _as_numbers(frame, exclude=("metric", "variable", "flag"))
        frame.attrs["units"] = self._units_of(frame["metric"], doc["variables"])
        return frame

    def exchange_ratios(self, constrain: Sequence[str] = ("glow_lb",), *,
                        metrics: Optional[Sequence[str]] = None, tolerance: float = 0.05):
        """The exchange ratios ``sssp sensitivity`` prints after the
        derivatives of a one_at_a_time study: d(of)/d(per) at each fixed
        metric of ``constrain`` (``["all"]``: every metric of ``metrics``),
        as a DataFrame of metric, of, per, ratio (in the unit of ``of`` per
        unit of ``per``; NaN where there is none) and flag.
        ``frame.attrs["units"]`` gives the variables' and metrics' units."""
        import pandas as pd
        doc = self._sensitivity_document(metrics, constrain, tolerance, 1000, 0.95, 1)
        if "exchange_ratios" not in doc:
            raise ValueError(f"{self.db}: study '{self.name}' is a {doc['design']} design: "
                             "exchange ratios need a one_at_a_time study")
        frame = pd.DataFrame(doc["exchange_ratios"], columns=["metric", "of", "per", "ratio",
                                                              "flag"])
        _as_numbers(frame, exclude=("metric", "of", "per", "flag"))
        frame.attrs.update(study=doc["study"], tolerance=doc["tolerance"],
                           units=self._units_of(frame["metric"], doc["variables"]))
        return frame

    def trade(self, x: str, y: str, metric: str = "glow_lb",
              at: Union[Mapping[str, float], Sequence[str], None] = None):
        """``sssp trade --x X --y Y --metric M --at VAR=VALUE``: ``metric``
        over two variables of a grid, as a DataFrame with the levels of ``y``
        down the index and those of ``x`` across the columns (both ascending):
        the carpet plot's data. A cell is NaN where its case failed, is
        pending or is missing; ``frame.attrs["cells"]`` holds what the CLI
        prints there instead, {(y, x): failure code, "pending" or "missing"}.
        On a grid of more variables every other one is held at one level:
        ``at`` ({variable: level} or "VAR=VALUE" texts), else the base case's
        value where that is a level, else the middle level;
        ``frame.attrs["at"]`` says which ({variable: level}) and
        ``attrs["slice"]`` how each was found. ``attrs["units"]`` gives the
        units of x, y and the metric; ``attrs["failed"]`` counts the failed
        cells. A name the study lacks or a value that is no level is a
        ValueError with the CLI's message."""
        import pandas as pd
        doc = json.loads(_sssp.trade_json(self.db, self.name, x, y, metric, _at_texts(at)))
        x_values, y_values = doc["x"]["values"], doc["y"]["values"]
        values, cells = [], {}
        for y_value, row in zip(y_values, doc["cells"]):
            values.append([_trade_value(cell, (y_value, x_value), cells)
                           for x_value, cell in zip(x_values, row)])
        frame = pd.DataFrame(values, index=pd.Index(y_values, name=y),
                             columns=pd.Index(x_values, name=x), dtype=float)
        slice_levels = doc.get("at", [])
        frame.attrs.update(study=doc["study"], metric=metric, x=x, y=y,
                           at={s["variable"]: s["value"] for s in slice_levels},
                           slice=slice_levels, cells=cells,
                           failed=sum(1 for row in doc["cells"] for cell in row
                                      if isinstance(cell, dict) and cell["status"] == "failed"),
                           units={name: self.units.get(name, unit_of(name))
                                  for name in (x, y, metric)})
        return frame

    def _sensitivity_document(self, metrics, constrain, tolerance, bootstrap, confidence,
                              bootstrap_seed) -> dict:
        request = _sssp.SensitivityRequest()
        request.metrics = list(metrics or [])
        request.constrain = list(constrain or [])
        request.tolerance = tolerance
        request.bootstrap = bootstrap
        request.confidence = confidence
        request.bootstrap_seed = bootstrap_seed
        return json.loads(_sssp.sensitivity_json(self.db, self.name, request))

    def _units_of(self, metrics, variables) -> Dict[str, str]:
        names = list(dict.fromkeys(list(metrics) + list(variables)))
        return {name: self.units.get(name, unit_of(name)) for name in names}

    def __repr__(self) -> str:
        return (f"<sssp.Study '{self.name}' ({self.mode}, {self.design_type}, {self.status}): "
                f"{len(self.variables)} variables, {len(self.metrics)} metrics>")


# The columns of a one_at_a_time sensitivity, as ``sssp sensitivity --format json`` names them.
SENSITIVITY_COLUMNS = ["metric", "variable", "base_value", "step", "base_metric", "derivative",
                       "elasticity", "forward", "backward", "second_derivative", "flag"]


def _measure_columns(design: str) -> List[str]:
    columns = ["metric", "variable", "n", "pearson", "spearman", "src", "prcc", "r2"]
    if design == "saltelli":
        columns += ["groups"] + [f"{index}{part}" for index in ("first_order", "total")
                                 for part in ("", "_low", "_high")]
    return columns


def _measure_record(measure: dict) -> dict:
    """A row of a sampled design's measures: the JSON's samples as n, each
    Sobol estimate as value, low and high columns."""
    record = {k: v for k, v in measure.items() if k not in ("samples", "first_order", "total")}
    record["n"] = measure["samples"]
    for index in ("first_order", "total"):
        if index in measure:
            estimate = measure[index] or {}
            record[index] = estimate.get("value")
            record[f"{index}_low"] = estimate.get("low")
            record[f"{index}_high"] = estimate.get("high")
    return record


def _as_numbers(frame, exclude: Sequence[str]) -> None:
    """Every column but ``exclude`` as numbers: the JSON's null (nothing
    printed) becomes NaN even where a whole column is null."""
    import pandas as pd
    for column in frame.columns:
        if column not in exclude:
            frame[column] = pd.to_numeric(frame[column], errors="raise")
            if frame[column].dtype == object:
                frame[column] = frame[column].astype(float)


def _at_texts(at) -> List[str]:
    """``--at`` texts: a mapping's items as "VAR=VALUE" (an integer as it
    is, any other number as the repr of its float: the shortest text that
    reads back to the same double, a NumPy number's too), or the texts given."""
    if at is None:
        return []
    if isinstance(at, str):
        return [at]
    if isinstance(at, Mapping):
        return [f"{name}={_number_text(value)}" for name, value in at.items()]
    return list(at)


def _number_text(value) -> str:
    return repr(int(value)) if isinstance(value, numbers.Integral) else repr(float(value))


def _trade_value(cell, key, texts: dict) -> float:
    """A trade cell as a number (NaN where there is none), with what the
    CLI prints in a cell without one put in ``texts[key]``."""
    if isinstance(cell, (int, float)):
        return float(cell)
    if cell is not None:
        status = cell["status"]
        texts[key] = (cell["failure_code"] if status == "failed"
                      else "missing" if status == "converged" else status)
    return float("nan")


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
