"""Studies from Python: run into a results database, read back into pandas."""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import warnings

import numpy as np
import pandas as pd
import pytest

import sssp


@pytest.fixture(scope="module")
def payload_db(tmp_path_factory, source_dir):
    db = tmp_path_factory.mktemp("study") / "results.sqlite"
    lines = []
    summary = sssp.run_study(source_dir / "studies/payload-sweep.json", db=db, threads=2,
                             progress=lines.append)
    assert summary["evaluated"] == 7 and summary["converged"] == 7 and summary["complete"]
    assert lines[0] == "study payload_sweep: 7 cases, 0 already stored, 7 to run"
    return db


def test_a_stored_study_is_listed_and_described(payload_db):
    db = sssp.open(payload_db)
    assert db.studies == ["payload_sweep"]
    study = db.study()
    assert study.name == "payload_sweep" and study.mode == "synthesis"
    assert study.design_type == "grid" and study.status == "complete"
    assert study.variables == ["payload_lb"]
    assert "glow_lb" in study.metrics
    assert study.units["payload_lb"] == "lb"
    assert study.units["glow_lb"] == "lb"
    assert study.units["staging_q_psf"] == "psf"
    assert study.levels["payload_lb"] == [15000, 20000, 25000, 30000, 35000, 40000, 45000]
    with pytest.raises(KeyError, match="no_such"):
        db["no_such"]


def sql_rows(db, study):
    with sqlite3.connect(db) as connection:
        columns = dict(connection.execute(
            "SELECT metric, column_name FROM metric_columns JOIN studies USING (study_id) "
            "WHERE studies.name = ?", (study.name,)).fetchall())
        select = ", ".join(['case_index', 'identity', 'status', "coalesce(failure_code, '')"]
                           + [f'"{v}"' for v in study.variables]
                           + [f'"{columns[m]}"' for m in study.metrics])
        table = "study_" + study.name
        return connection.execute(f"SELECT {select} FROM {table} ORDER BY case_index").fetchall()


def test_the_frame_equals_the_sql_rows(payload_db):
    study = sssp.open(payload_db)["payload_sweep"]
    frame = study.frame()
    metric_columns = [study.metric_columns[m] for m in study.metrics]
    # payload_lb is a variable and a metric: the metric's column is metric_payload_lb.
    assert study.metric_columns["payload_lb"] == "metric_payload_lb"
    assert list(frame.columns) == (["case_index", "identity", "role", "role_variable", "status",
                                    "failure_code"] + study.variables + metric_columns)
    rows = sql_rows(payload_db, study)
    assert len(frame) == len(rows) == 7
    names = ["case_index", "identity", "status", "failure_code"] + study.variables + metric_columns
    for row, (_, record) in zip(rows, frame.iterrows()):
        for name, stored in zip(names, row):
            value = record[name]
            if stored is None:
                assert isinstance(value, float) and np.isnan(value), name
            else:
                assert value == stored, name


def test_frames_stream_in_chunks_that_join_to_the_frame(payload_db):
    study = sssp.open(payload_db)["payload_sweep"]
    chunks = list(study.frames(chunk=3, metrics=["glow_lb"]))
    assert [len(c) for c in chunks] == [3, 3, 1]
    joined = pd.concat(chunks, ignore_index=True)
    assert list(joined.columns)[-2:] == ["payload_lb", "glow_lb"]
    pd.testing.assert_series_equal(joined["glow_lb"], study.frame()["glow_lb"])


def test_a_rerun_resumes_and_evaluates_nothing(payload_db, source_dir):
    summary = sssp.run_study(source_dir / "studies/payload-sweep.json", db=payload_db,
                             progress=False)
    assert summary["to_run"] == 0 and summary["evaluated"] == 0 and summary["complete"]


def test_the_stored_metrics_equal_synthesize(payload_db, source_dir):
    study = sssp.open(payload_db)["payload_sweep"]
    frame = study.frame()
    case = sssp.read_case(source_dir / "studies/decks/baseline-25klb.deck")
    case["orbiter.C(103)"] = 35000
    result = sssp.synthesize(case)
    row = frame[frame["payload_lb"] == 35000].iloc[0]
    for name in study.metrics:
        assert row[study.metric_columns[name]] == result.metrics[name], name


CHILD = textwrap.dedent("""
    import sys
    import sssp
    def progress(line):
        print(line, flush=True)
    try:
        sssp.run_study(sys.argv[1], db=sys.argv[2], threads=1, progress=progress)
    except sssp.Interrupted as stopped:
        print("INTERRUPTED", stopped.summary["evaluated"], flush=True)
        sys.exit(4)
    print("COMPLETE", flush=True)
""")


def test_sigint_during_run_study_leaves_a_resumable_study(tmp_path, source_dir, sssp_cli):
    study_file = source_dir / "benchmarks/scaling-study.json"  # 2,000 cases
    db = tmp_path / "interrupted.sqlite"
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(study_file), str(db)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env=os.environ)
    first = child.stdout.readline()
    assert first.startswith("study scaling_2000: 2000 cases"), first + child.stderr.read()
    child.send_signal(signal.SIGINT)  # as Ctrl-C at a terminal
    out, err = child.communicate(timeout=300)
    assert child.returncode == 4, out + err
    interrupted = [line for line in out.splitlines() if line.startswith("INTERRUPTED")]
    assert len(interrupted) == 1, out
    evaluated = int(interrupted[0].split()[1])

    study = sssp.open(db)["scaling_2000"]
    assert study.status == "interrupted"
    frame = study.frame(metrics=["glow_lb"])
    pending = int((frame["status"] == "pending").sum())
    assert pending > 0 and pending == 2000 - evaluated
    status = subprocess.run([sssp_cli, "study", "status", "--db", str(db)], capture_output=True,
                            text=True, check=True).stdout
    assert "(synthesis, interrupted)" in status

    summary = sssp.run_study(study_file, db=db, threads=2, progress=False)
    assert summary["to_run"] == pending and summary["evaluated"] == pending
    assert summary["complete"]
    assert sssp.open(db)["scaling_2000"].status == "complete"


def test_best_gives_the_rows_of_sssp_best(payload_db, sssp_cli):
    study = sssp.open(payload_db)["payload_sweep"]
    best = study.best("glow_lb", constraints=["max_q_psf<=2000"], n=3)
    assert list(best.columns[:4]) == ["case_index", "identity", "status", "payload_lb"]
    assert list(best.columns[-2:]) == ["glow_lb", "margin max_q_psf<=2000"]
    frame = study.frame()
    lightest = frame.sort_values(["glow_lb", "case_index"]).head(3)
    assert list(best["case_index"]) == list(lightest["case_index"])
    assert list(best["glow_lb"]) == list(lightest["glow_lb"])
    assert best.attrs["counts"]["feasible"] == 7
    done = subprocess.run([sssp_cli, "best", "--db", str(payload_db), "--metric", "glow_lb",
                           "--constraint", "max_q_psf<=2000", "-n", "3", "--json"],
                          capture_output=True, text=True, check=True)
    cli = json.loads(done.stdout)
    assert [r["case_index"] for r in cli["designs"]] == list(best["case_index"])
    with pytest.raises(ValueError, match="no_such_metric"):
        study.best("no_such_metric")


def test_opening_a_schema1_database_warns_of_its_conversion_once(source_dir, tmp_path):
    # The store says what opening it did; the module says it as a warning,
    # as the CLI prints it: once, when the conversion happens.
    db = tmp_path / "old.sqlite"
    db.write_bytes((source_dir / "tests/data/store/schema1.sqlite").read_bytes())
    with pytest.warns(UserWarning, match="converted from results schema 1 to 3"):
        database = sssp.open(db)
    assert len(database.studies) == 3
    assert (tmp_path / "old.sqlite.schema1.bak").exists()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert sssp.open(db).studies == database.studies
