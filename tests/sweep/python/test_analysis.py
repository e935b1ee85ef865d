"""Study.sensitivity, Study.exchange_ratios, Study.trade and Study.best against
what `sssp sensitivity`, `sssp trade` and `sssp best` print on the same
database (their --format json numbers, which carry every digit)."""

import json
import math
import subprocess
import textwrap

import pytest

import sssp


def run_cli(sssp_cli, *args):
    done = subprocess.run([sssp_cli, *map(str, args)], capture_output=True, text=True)
    return done


def cli_json(sssp_cli, *args):
    done = run_cli(sssp_cli, *args, "--format", "json")
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def cli_refusal(sssp_cli, *args) -> str:
    """The CLI's message for bad input (exit 2), as the module words it:
    "DB: error: MESSAGE" becomes "DB: MESSAGE"."""
    done = run_cli(sssp_cli, *args)
    assert done.returncode == 2, (done.returncode, done.stdout, done.stderr)
    line = done.stderr.strip().splitlines()[-1]
    return line.replace(": error: ", ": ", 1)


def same_number(value, printed) -> bool:
    """A frame's value against the CLI's JSON value: null is NaN, else equal bits."""
    if printed is None:
        return math.isnan(value)
    return value == printed


def run(study_file, db):
    summary = sssp.run_study(study_file, db=db, threads=2, progress=False)
    assert summary["complete"]
    return summary


@pytest.fixture(scope="module")
def derivatives_db(tmp_path_factory, source_dir):
    db = tmp_path_factory.mktemp("derivatives") / "results.sqlite"
    run(source_dir / "studies/baseline-derivatives.json", db)
    return db


@pytest.fixture(scope="module")
def lhs_db(tmp_path_factory, source_dir):
    db = tmp_path_factory.mktemp("lhs") / "results.sqlite"
    summary = run(source_dir / "studies/baseline-lhs.json", db)
    assert summary["converged"] > 0 and summary["failed"] > 0  # n must count the converged
    return db


@pytest.fixture(scope="module")
def grid_db(tmp_path_factory, source_dir):
    """A 3 x 2 x 2 grid, two of whose cases fail: a trade over two of its
    variables is a slice at a level of the third."""
    folder = tmp_path_factory.mktemp("grid")
    study_file = folder / "grid.json"
    study_file.write_text(textwrap.dedent(f"""\
        {{"name": "tw_isp_payload",
          "base": "{source_dir / 'studies/decks/baseline-25klb.deck'}",
          "mode": "synthesis",
          "variables": [
            {{"name": "liftoff_tw", "parameter": "booster.CTHRST", "values": [1.2, 1.35, 1.5]}},
            {{"alias": "orbiter_isp_vac_s", "values": [440, 460]}},
            {{"alias": "staging_q_psf", "values": [10, 30]}}
          ],
          "design": {{"type": "grid"}}}}
        """))
    db = folder / "results.sqlite"
    summary = run(study_file, db)
    assert summary["failed"] == 2
    return db


def test_sensitivity_equals_sssp_sensitivity(derivatives_db, sssp_cli):
    study = sssp.open(derivatives_db).study()
    frame = study.sensitivity()
    cli = cli_json(sssp_cli, "sensitivity", "--db", derivatives_db, "--no-store")
    assert list(frame.columns) == list(cli["sensitivities"][0].keys())
    assert len(frame) == len(cli["sensitivities"]) == len(study.metrics) * 3
    for row, printed in zip(frame.to_dict("records"), cli["sensitivities"]):
        for column, value in printed.items():
            if isinstance(value, str):
                assert row[column] == value, (column, printed)
            else:
                assert same_number(row[column], value), (column, row[column], printed)
    assert frame.attrs["study"] == "baseline_derivatives"
    assert frame.attrs["design"] == "one_at_a_time"
    assert frame.attrs["base_status"] == cli["base_status"] == "converged"
    assert frame.attrs["tolerance"] == 0.05
    units = frame.attrs["units"]
    assert units["glow_lb"] == "lb" and units["orbiter_isp_vac_s"] == "s"
    assert units["staging_q_psf"] == "psf" and units["payload_lb"] == "lb"
    # The printed table shows the same numbers to its 6 digits.
    table = run_cli(sssp_cli, "sensitivity", "--db", derivatives_db, "--no-store").stdout
    glow_isp = frame[(frame.metric == "glow_lb") & (frame.variable == "orbiter_isp_vac_s")]
    assert f"{glow_isp.derivative.iloc[0]:.6g}" in table


def test_sensitivity_of_named_metrics_and_its_tolerance_equal_the_cli(derivatives_db, sssp_cli):
    study = sssp.open(derivatives_db).study()
    frame = study.sensitivity(["glow_lb", "max_q_psf"], tolerance=0.001)
    cli = cli_json(sssp_cli, "sensitivity", "--db", derivatives_db, "--no-store",
                   "--metric", "glow_lb", "--metric", "max_q_psf", "--tolerance", "0.001")
    assert list(frame.metric) == [s["metric"] for s in cli["sensitivities"]]
    assert list(frame.flag) == [s["flag"] for s in cli["sensitivities"]]
    assert "nonlinear" in list(frame.flag)  # the tolerance reached the computation
    assert all(same_number(v, s["derivative"])
               for v, s in zip(frame.derivative, cli["sensitivities"]))


def test_exchange_ratios_equal_the_cli(derivatives_db, sssp_cli):
    study = sssp.open(derivatives_db).study()
    for constrain, metrics in ((["glow_lb"], []), (["all"], ["glow_lb", "orbiter_gross_lb"])):
        frame = study.exchange_ratios(constrain, metrics=metrics or None)
        args = ["sensitivity", "--db", derivatives_db, "--no-store"]
        args += [a for c in constrain for a in ("--constrain", c)]
        args += [a for m in metrics for a in ("--metric", m)]
        cli = cli_json(sssp_cli, *args)["exchange_ratios"]
        assert len(frame) == len(cli) > 0
        for row, printed in zip(frame.to_dict("records"), cli):
            assert (row["metric"], row["of"], row["per"], row["flag"]) == (
                printed["metric"], printed["of"], printed["per"], printed["flag"])
            assert same_number(row["ratio"], printed["ratio"])
    assert frame.attrs["units"]["payload_lb"] == "lb"


def test_sensitivity_of_a_sampled_study_counts_its_converged_cases(lhs_db, sssp_cli):
    study = sssp.open(lhs_db).study()
    frame = study.sensitivity()
    cli = cli_json(sssp_cli, "sensitivity", "--db", lhs_db, "--no-store")["measures"]
    assert list(frame.columns) == ["metric", "variable", "n", "pearson", "spearman", "src",
                                   "prcc", "r2"]
    assert len(frame) == len(cli) == len(study.metrics) * 4
    cases = study.frame()
    converged = cases[cases.status == "converged"]
    glow = frame[frame.metric == "glow_lb"]
    assert list(glow.n) == [converged.glow_lb.notna().sum()] * 4
    assert 0 < glow.n.iloc[0] < len(cases)
    for row, printed in zip(frame.to_dict("records"), cli):
        assert (row["metric"], row["variable"], row["n"]) == (
            printed["metric"], printed["variable"], printed["samples"])
        for measure in ("pearson", "spearman", "src", "prcc", "r2"):
            assert same_number(row[measure], printed[measure]), (measure, printed)
    assert frame.attrs["design"] == "latin_hypercube"
    assert frame.attrs["units"]["liftoff_tw"] == "-"
    with pytest.raises(ValueError, match="exchange ratios need a one_at_a_time study"):
        study.exchange_ratios()


def test_trade_at_a_level_equals_sssp_trade(grid_db, sssp_cli):
    study = sssp.open(grid_db).study()
    for at, at_args in (({"staging_q_psf": 30}, ["--at", "staging_q_psf=30"]),
                        (["staging_q_psf=10"], ["--at", "staging_q_psf=10"]),
                        (None, [])):
        frame = study.trade("liftoff_tw", "orbiter_isp_vac_s", "glow_lb", at=at)
        cli = cli_json(sssp_cli, "trade", "--db", grid_db, "--x", "liftoff_tw",
                       "--y", "orbiter_isp_vac_s", "--metric", "glow_lb", *at_args)
        assert list(frame.columns) == cli["x"]["values"]
        assert list(frame.index) == cli["y"]["values"]
        assert frame.columns.name == "liftoff_tw" and frame.index.name == "orbiter_isp_vac_s"
        for row, printed in zip(frame.itertuples(index=False), cli["cells"]):
            for value, cell in zip(row, printed):
                if isinstance(cell, float):
                    assert value == cell
                else:
                    assert math.isnan(value)
        assert frame.attrs["at"] == {s["variable"]: s["value"] for s in cli["at"]}
        assert frame.attrs["slice"] == cli["at"]
        texts = {(cli["y"]["values"][i], cli["x"]["values"][j]): cell["failure_code"]
                 for i, row in enumerate(cli["cells"]) for j, cell in enumerate(row)
                 if isinstance(cell, dict)}
        assert frame.attrs["cells"] == texts
        assert frame.attrs["failed"] == len(texts)
    # Not given: the base case's value, a level.
    assert frame.attrs["slice"][0]["source"] == "base"
    assert frame.attrs["at"] == {"staging_q_psf": 10}
    assert frame.attrs["units"] == {"liftoff_tw": "-", "orbiter_isp_vac_s": "s",
                                    "glow_lb": "lb"}
    # The frame's cells are the stored cases' metric.
    at_30 = study.trade("liftoff_tw", "orbiter_isp_vac_s", at={"staging_q_psf": 30})
    assert at_30.attrs["cells"] == {(440.0, 1.5): "ascent_failed",
                                    (460.0, 1.5): "subterranean_flight"}
    cases = study.frame()
    for case in cases[cases.staging_q_psf == 30].itertuples():
        assert same_number(at_30.loc[case.orbiter_isp_vac_s, case.liftoff_tw], case.glow_lb
                           if case.status == "converged" else None)


def test_refusals_raise_with_the_message_the_cli_prints(derivatives_db, grid_db, sssp_cli):
    grid = sssp.open(grid_db).study()
    trade = ["trade", "--db", grid_db, "--x", "liftoff_tw", "--y", "orbiter_isp_vac_s"]
    cases = (
        (lambda: grid.trade("liftoff_tw", "orbiter_isp_vac_s", at={"staging_q_psf": 20}),
         trade + ["--metric", "glow_lb", "--at", "staging_q_psf=20"]),
        (lambda: grid.trade("liftoff_tw", "no_such_variable"),
         ["trade", "--db", grid_db, "--x", "liftoff_tw", "--y", "no_such_variable",
          "--metric", "glow_lb"]),
        (lambda: grid.trade("liftoff_tw", "orbiter_isp_vac_s", "no_such_metric"),
         trade + ["--metric", "no_such_metric"]),
        (lambda: grid.sensitivity(),
         ["sensitivity", "--db", grid_db, "--no-store"]),
        (lambda: sssp.open(derivatives_db).study().sensitivity(["no_such_metric"]),
         ["sensitivity", "--db", derivatives_db, "--no-store", "--metric", "no_such_metric"]),
    )
    for call, args in cases:
        with pytest.raises(ValueError) as raised:
            call()
        assert str(raised.value) == cli_refusal(sssp_cli, *args), args
    assert "staging_q_psf" in cli_refusal(sssp_cli, *cases[0][1])  # the level's variable named
    with pytest.raises(KeyError) as raised:
        sssp.open(grid_db).study("no_such_study")
    assert raised.value.args[0] == cli_refusal(sssp_cli, "sensitivity", "--db", grid_db,
                                               "--study", "no_such_study", "--no-store")


def test_best_equals_sssp_best(grid_db, sssp_cli):
    study = sssp.open(grid_db).study()
    cases = study.frame()
    # A constraint that half the converged designs meet.
    constraint = f"max_q_psf<={cases.max_q_psf[cases.status == 'converged'].median():.1f}"
    frame = study.best("glow_lb", constraints=[constraint], n=5)
    done = run_cli(sssp_cli, "best", "--db", grid_db, "--metric", "glow_lb", "--constraint",
                   constraint, "-n", "5", "--json")
    assert done.returncode == 0, done.stderr
    cli = json.loads(done.stdout)
    assert frame.attrs["counts"] == cli["counts"]
    assert 0 < cli["counts"]["feasible"] < cli["counts"]["converged"]
    assert cli["counts"]["failed"] == 2
    assert len(frame) == len(cli["designs"]) > 0
    for row, design in zip(frame.to_dict("records"), cli["designs"]):
        assert (row["case_index"], row["identity"], row["status"]) == (
            design["case_index"], design["identity"], design["status"])
        for name, value in {**design["variables"], **design["metrics"]}.items():
            assert same_number(row[name], value), (name, design)
        assert same_number(row[f"margin {constraint}"], design["margins"][constraint])


def test_sensitivity_of_a_saltelli_study_gives_the_sobol_indices(tmp_path, source_dir, sssp_cli):
    study_file = tmp_path / "saltelli.json"
    study_file.write_text(json.dumps({
        "name": "tw_isp_saltelli",
        "base": str(source_dir / "studies/decks/baseline-25klb.deck"),
        "mode": "synthesis",
        "variables": [
            {"name": "liftoff_tw", "parameter": "booster.CTHRST",
             "range": {"from": 1.2, "to": 1.4, "count": 2}},
            {"alias": "orbiter_isp_vac_s", "range": {"from": 440, "to": 470, "count": 2}}],
        "design": {"type": "saltelli", "samples": 16, "seed": 3}}))
    db = tmp_path / "results.sqlite"
    run(study_file, db)
    frame = sssp.open(db).study().sensitivity(["glow_lb"], bootstrap=50, confidence=0.9,
                                              bootstrap_seed=7)
    cli = cli_json(sssp_cli, "sensitivity", "--db", db, "--no-store", "--metric", "glow_lb",
                   "--bootstrap", "50", "--confidence", "0.9", "--bootstrap-seed", "7")
    assert frame.attrs["bootstrap"] == cli["bootstrap"] == {"resamples": 50, "confidence": 0.9,
                                                           "seed": 7}
    assert list(frame.columns[-7:]) == ["groups", "first_order", "first_order_low",
                                        "first_order_high", "total", "total_low", "total_high"]
    assert len(frame) == len(cli["measures"]) == 2
    for row, printed in zip(frame.to_dict("records"), cli["measures"]):
        assert (row["n"], row["groups"]) == (printed["samples"], printed["groups"])
        assert row["groups"] > 0 and printed["first_order"] is not None
        assert not math.isnan(row["total"])
        for index in ("first_order", "total"):
            for part, key in (("", "value"), ("_low", "low"), ("_high", "high")):
                assert same_number(row[index + part], printed[index][key]), (index, part)
    with pytest.raises(ValueError, match="confidence level"):
        sssp.open(db).study().sensitivity(confidence=1.5)
