"""The SSSP engine and its results database from Python (docs/python.md).

    import sssp
    case = sssp.read_case("studies/decks/baseline-25klb.deck")
    case["orbiter.C(103)"] = 40000          # the payload, by the manual's name
    result = sssp.synthesize(case)          # result.metrics["glow_lb"], result.units
    flight = sssp.fly(case)                 # flight.history (NumPy), flight.frame()
    results = sssp.evaluate_many(cases, threads=4)
    sssp.run_study("studies/payload-sweep.json", db="results.sqlite")
    study = sssp.open("results.sqlite").study("payload_sweep")
    study.frame()                           # pandas, one row per case
    study.sensitivity(), study.trade("liftoff_tw", "orbiter_isp_vac_s", at={"payload_lb": 40000})

The engine runs without the GIL, so Python threads evaluate cases in parallel.
"""

from __future__ import annotations

import os
import sys
from typing import Callable, Iterable, List, Optional, Union

from . import _sssp
from ._errors import Diagnostic, InputError, InputWarning, Interrupted, StoreError
from ._results import Flight, Result, unit_of
from ._study import Database, Study

Case = _sssp.Case

#: "0.2.0 (commit 5b69b5b1e2a3, RelWithDebInfo, GNU 12.2.0)": the version and the
#: build it came from, as ``sssp --version`` prints it.
__version__ = _sssp.build_description
version = _sssp.version
commit = _sssp.commit

__all__ = [
    "Case", "Database", "Diagnostic", "Flight", "InputError", "InputWarning", "Interrupted",
    "Result", "StoreError", "Study", "evaluate_many", "fly", "open", "read_case", "read_cases",
    "read_deck", "run_study", "synthesize", "unit_of",
]

PathLike = Union[str, os.PathLike]


def read_deck(path: PathLike) -> List[Case]:
    """Every case of a card deck (manual §4.1), each fully resolved (MULT=1
    chains, JO/JB carry-over). Raises InputError naming file, line, column
    and parameter; warnings come as InputWarning."""
    return _sssp.read_deck(os.fspath(path))


def read_cases(path: PathLike) -> List[Case]:
    """Every case of a deck or JSON case file (chosen by content)."""
    return _sssp.read_cases(os.fspath(path))


def read_case(source: Union[PathLike, dict], number: int = 1) -> Case:
    """One case: case ``number`` (one-based) of a deck or JSON case file, or
    a JSON case given as a dict ({"orbiter": {"C(103)": 25000}, ...}, the
    form of schemas/case.schema.json; errors name its line in the dict's
    JSON text, "<dict>")."""
    if isinstance(source, dict):
        import json
        cases = _sssp.read_json_text(json.dumps(source, indent=2), "<dict>")
        if not 1 <= number <= len(cases):
            raise IndexError(f"the dict holds {len(cases)} cases, not case {number}")
        return cases[number - 1]
    return _sssp.read_case_of_file(os.fspath(source), number)


def synthesize(case: Case) -> Result:
    """The synthesis of one case, as ``sssp run`` runs it (the default budget,
    a cold start). The GIL is released while it runs."""
    return Result(_sssp.synthesize(case))


def evaluate_many(cases: Iterable[Case], threads: int = 0) -> List[Result]:
    """The synthesis of every case on ``threads`` oneTBB workers (0: every
    core), in the order given; each the same Result as synthesize gives."""
    return [Result(raw) for raw in _sssp.evaluate_many(list(cases), threads)]


def fly(case: Case) -> Flight:
    """$DATA1 flown as given with its GIS blocks (``sssp trajectory``): no
    sizing. The time history is ``flight.history`` (NumPy) or ``flight.frame()``."""
    return Flight(_sssp.fly(case))


def _stderr_line(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def run_study(path: PathLike, db: PathLike, threads: int = 0, *,
              progress: Union[bool, Callable[[str], None]] = True,
              progress_seconds: float = 10.0, extend: bool = False, rerun: bool = False,
              warm_start: Optional[str] = None) -> dict:
    """Runs a study into a results database, as ``sssp study run PATH --db DB``:
    registration, then every pending case (a rerun resumes; stored cases are
    not evaluated again). ``progress``: True prints the progress lines to
    sys.stderr, a callable receives each line, False prints none.

    Ctrl-C stops it as the CLI's SIGINT does: no case starts after it, every
    finished case is committed and the study is marked interrupted; it then
    raises Interrupted (a KeyboardInterrupt) carrying the summary. Returns the
    summary: total_cases, to_run, evaluated, converged, failed, failures,
    already_stored, complete, wall_s, pending, ..."""
    options = _sssp.RunStudyOptions()
    options.threads = threads
    options.extend = extend
    options.rerun = rerun
    options.warm_start = warm_start or ""
    options.progress_seconds = progress_seconds
    sink = _stderr_line if progress is True else (progress or None)
    return _sssp.run_study(os.fspath(path), os.fspath(db), options, sink)


def open(db: PathLike) -> Database:  # noqa: A001 (sssp.open, as sqlite3.connect)
    """A results database opened for reading: ``.studies`` lists its studies."""
    return Database(db)
