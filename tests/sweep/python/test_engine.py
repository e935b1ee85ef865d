"""The engine from Python: cases, the synthesis, a flight, many cases at once."""

import json
import math
import subprocess
import sys
import threading
import warnings

import numpy as np
import pytest

import sssp


def test_version_names_the_version_and_commit():
    assert sssp.__version__.startswith(sssp.version + " (commit ")
    assert sssp.commit in sssp.__version__


def test_a_deck_reads_to_its_cases(source_dir):
    cases = sssp.read_deck(source_dir / "studies/decks/two-case-example.deck")
    assert len(cases) == 2
    assert all(isinstance(c, sssp.Case) for c in cases)
    assert sssp.read_case(source_dir / "studies/decks/two-case-example.deck", 2) == cases[1]
    with pytest.raises(sssp.InputError, match="holds 2 cases, not case 3"):
        sssp.read_case(source_dir / "studies/decks/two-case-example.deck", 3)


def test_a_parameter_is_read_and_set_by_the_manuals_name(baseline_deck):
    case = sssp.read_case(baseline_deck)
    assert case["orbiter.C(103)"] == 25000.0
    case["orbiter.C(103)"] = 40000
    assert case["orbiter.C(103)"] == 40000.0
    assert json.loads(case.to_json())["orbiter"]["C(103)"] == 40000
    copy = case.copy()
    copy["orbiter.C(103)"] = 30000
    assert case["orbiter.C(103)"] == 40000.0 and copy != case
    # A range sets every element, as a study variable does.
    case["synthesis.IVACO(5..7)"] = 455.0
    assert case["synthesis.IVACO(5..7)"] == [455.0, 455.0, 455.0]


def test_a_dict_reads_as_a_json_case():
    case = sssp.read_case({"title": "from a dict", "orbiter": {"C(103)": 12345},
                           "synthesis": {"IDVEL": 30500}})
    assert case.title == "from a dict"
    assert case["orbiter.C(103)"] == 12345.0


def run_json(sssp_cli, case_file, tmp_path):
    out = tmp_path / "run.json"
    subprocess.run([sssp_cli, "run", "-q", str(case_file), "--json", str(out)], check=True,
                   capture_output=True)
    return json.loads(out.read_text())


def test_synthesize_gives_the_metrics_of_sssp_run_json_bit_for_bit(sssp_cli, baseline_deck,
                                                                     tmp_path):
    case = sssp.read_case(baseline_deck)
    case["orbiter.C(103)"] = 40000
    case_file = tmp_path / "case.json"
    case_file.write_text(case.to_json())
    [expected] = run_json(sssp_cli, case_file, tmp_path)
    result = sssp.synthesize(case)
    assert result.status == expected["status"] == "converged"
    assert result.converged and result.failure_code == ""
    assert result.notes == expected["notes"]
    assert len(result.metrics) > 40
    # The JSON object's keys are sorted; the Result keeps the engine's order.
    assert sorted(result.metrics) == sorted(expected["metrics"])
    for name, value in expected["metrics"].items():
        # JSON keeps 17 significant digits: the same double, bit for bit.
        assert result.metrics[name].hex() == float(value).hex(), name
    assert result.passes == expected["passes"]
    assert result.rhs_evaluations == expected["rhs_evaluations"]
    assert result.integration_steps == expected["integration_steps"]
    assert result.units["glow_lb"] == "lb"
    assert result.units["staging_q_psf"] == "psf"
    assert list(result.passes_frame()["glow_lb"]) == [p["glow_lb"] for p in expected["passes"]]


def test_a_failed_synthesis_carries_its_code_and_message(sssp_cli, baseline_deck, tmp_path):
    case = sssp.read_case(baseline_deck)
    case["booster.CTHRST"] = 0.9  # a liftoff thrust below the vehicle's weight
    case_file = tmp_path / "case.json"
    case_file.write_text(case.to_json())
    [expected] = run_json_allowing_failure(sssp_cli, case_file, tmp_path)
    result = sssp.synthesize(case)
    assert result.status == "failed" == expected["status"]
    assert result.failure_code == expected["failure_code"] == "ascent_failed"
    assert result.message == expected["message"] != ""


def run_json_allowing_failure(sssp_cli, case_file, tmp_path):
    out = tmp_path / "run.json"
    done = subprocess.run([sssp_cli, "run", "-q", str(case_file), "--json", str(out)],
                          capture_output=True)
    assert done.returncode == 3, done.stderr  # some case did not converge
    return json.loads(out.read_text())


def test_evaluate_many_on_two_threads_equals_one_thread(baseline_deck):
    base = sssp.read_case(baseline_deck)
    cases = []
    for payload in (15000, 20000, 25000, 30000, 35000, 40000):
        case = base.copy()
        case["orbiter.C(103)"] = payload
        cases.append(case)
    one = sssp.evaluate_many(cases, threads=1)
    two = sssp.evaluate_many(cases, threads=2)
    assert [r.metrics for r in one] == [r.metrics for r in two]
    assert [r.passes for r in one] == [r.passes for r in two]
    assert len({r.metrics["glow_lb"] for r in one}) == len(cases)  # six different vehicles
    assert sssp.synthesize(cases[3]).metrics == one[3].metrics


def test_the_gil_is_released_while_a_case_runs(baseline_deck):
    # With a switch interval of 1000 s the thread that holds the GIL keeps it
    # until it lets go itself. The worker runs cases until the main thread
    # asks it to stop; the main thread can ask only while the worker is
    # inside synthesize, and only if synthesize released the GIL. Without the
    # release the worker runs all its cases and never sees the request. No
    # clock is read: a loaded machine only makes the worker run more cases.
    case = sssp.read_case(baseline_deck)
    most_cases = 2000
    state = {"stop": False, "cases": 0}
    started = threading.Event()

    def work():
        started.set()
        while not state["stop"] and state["cases"] < most_cases:
            sssp.synthesize(case)
            state["cases"] += 1

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker = threading.Thread(target=work)
        worker.start()
        started.wait()
        state["stop"] = True
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    assert state["cases"] < most_cases, "the main thread never ran while a case ran"


def test_fly_gives_the_time_history_as_a_structured_array_and_a_frame(source_dir, sssp_cli,
                                                                       tmp_path):
    deck = source_dir / "studies/decks/gtsm-single-stage.deck"
    case = sssp.read_case(deck)
    flight = sssp.fly(case)
    assert flight.converged, flight.message
    history = flight.history
    assert isinstance(history, np.ndarray) and history.dtype.names[:3] == ("section", "point",
                                                                           "absolute_time")
    assert len(history) > 10
    assert set(history["point"]) <= {"start", "step", "end"}
    assert np.all(np.diff(history["absolute_time"]) >= 0)
    assert flight.units["altitude"] == "ft"
    frame = flight.frame()
    assert list(frame.columns) == list(history.dtype.names)
    # The same points as `sssp trajectory --csv`.
    csv = tmp_path / "flight.csv"
    subprocess.run([sssp_cli, "trajectory", str(deck), "--csv", str(csv)], check=True,
                   capture_output=True)
    import pandas as pd
    expected = pd.read_csv(csv)
    assert len(expected) == len(frame)
    altitude = next(c for c in expected.columns if c.startswith("8 altitude"))
    np.testing.assert_allclose(frame["altitude"], expected[altitude], rtol=1e-12)


def test_an_input_warning_is_a_python_warning(baseline_deck):
    case = sssp.read_case(baseline_deck)
    with pytest.warns(sssp.InputWarning, match="an orbiter input in the booster"):
        case["booster.C(129)"] = 1000  # the orbiter's fixed thrust per engine
    assert case["booster.C(129)"] == 1000.0
