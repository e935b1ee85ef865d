"""Fixtures of the sssp Python tests (ctest runs them: tests/CMakeLists.txt).

SSSP_SOURCE_DIR names the source tree and SSSP_CLI the built sssp program;
PYTHONPATH puts the built package (build/sweep/python) first.
"""

import os
import pathlib

import pytest


@pytest.fixture(scope="session")
def source_dir() -> pathlib.Path:
    return pathlib.Path(os.environ["SSSP_SOURCE_DIR"])


@pytest.fixture(scope="session")
def sssp_cli() -> str:
    return os.environ["SSSP_CLI"]


@pytest.fixture(scope="session")
def baseline_deck(source_dir) -> pathlib.Path:
    return source_dir / "studies/decks/baseline-25klb.deck"


# A test that skips passes CI without checking anything: here it fails.
@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.skipped:
        report.outcome = "failed"
        report.longrepr = f"{item.nodeid}: a test of this suite may not skip ({report.longrepr})"
