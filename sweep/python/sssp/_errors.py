"""The exceptions and warnings of the sssp package.

Every error a reader of decks, JSON cases or studies finds carries where it is
(file, line, column: one-based, None when unknown), the parameter it concerns
and what is wrong: the same diagnostics ``sssp`` prints, one line each.
"""

from __future__ import annotations

import warnings
from typing import NamedTuple, Optional, Sequence


class Diagnostic(NamedTuple):
    """One finding of a reader: ``file:line:column: error: PARAMETER: message``."""

    severity: str  # "error" or "warning"
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    parameter: Optional[str]
    message: str
    text: str  # the line sssp prints

    @classmethod
    def from_tuple(cls, item: Sequence) -> "Diagnostic":
        severity, file, line, column, parameter, message, text = item
        return cls(severity, file or None, line or None, column or None, parameter or None,
                   message, text)

    def __str__(self) -> str:
        return self.text


class InputError(ValueError):
    """Bad input: a deck, JSON case, study or parameter that cannot be read.

    ``file``, ``line``, ``column`` and ``parameter`` are those of the first
    error; ``diagnostics`` holds every error found (each a Diagnostic).
    """

    def __init__(self, diagnostics):
        self.diagnostics = [d if isinstance(d, Diagnostic) else Diagnostic.from_tuple(d)
                            for d in diagnostics]
        first = self.diagnostics[0] if self.diagnostics else None
        self.file = first.file if first else None
        self.line = first.line if first else None
        self.column = first.column if first else None
        self.parameter = first.parameter if first else None
        self.message = first.message if first else ""
        super().__init__("\n".join(d.text for d in self.diagnostics))


class InputWarning(UserWarning):
    """An input that reads but may not do what was meant (sssp prints it as a warning)."""

    def __init__(self, diagnostic: Diagnostic):
        self.diagnostic = diagnostic
        super().__init__(diagnostic.text)


class StoreError(RuntimeError):
    """The results database failed (sssp exits 5). ``extended_code`` is SQLite's
    extended result code (SQLITE_BUSY, SQLITE_FULL, ...), 0 when not SQLite's own."""

    def __init__(self, message: str, extended_code: int = 0):
        self.extended_code = extended_code
        super().__init__(message)


class Interrupted(KeyboardInterrupt):
    """A study run stopped by Ctrl-C, as ``sssp study run`` stops on SIGINT
    (exit 4): no case started after it, every finished case is committed and
    the study is marked interrupted; run it again to resume. ``summary`` is
    what run_study would have returned."""

    def __init__(self, summary: dict):
        self.summary = summary
        super().__init__(f"interrupted: {summary['evaluated']} cases committed; "
                         "run again to resume")


def warn_all(items) -> None:
    for item in items:
        warnings.warn(InputWarning(Diagnostic.from_tuple(item)), stacklevel=3)


def raise_interrupted(summary: dict) -> None:
    raise Interrupted(dict(summary))
