"""Errors are Python exceptions that carry file, line, column and parameter."""

import pytest

import sssp


def test_a_deck_error_names_file_line_column_and_parameter(tmp_path, baseline_deck):
    lines = baseline_deck.read_text().splitlines()
    # Line 4 of the deck, from card column 2: a parameter the manual does not know.
    lines[3] = " C(103)=25000., XNCREW=2., C(97)=200., C(75)=300., C(76)=1000.,"
    deck = tmp_path / "bad.deck"
    deck.write_text("\n".join(lines) + "\n")
    with pytest.raises(sssp.InputError) as caught:
        sssp.read_deck(deck)
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.file == str(deck)
    assert error.line == 4
    assert error.column == 17
    assert error.parameter == "XNCREW"
    assert "did you mean NCREW?" in error.message
    assert str(error).startswith(f"{deck}:4:17: error: XNCREW: ")
    assert error.diagnostics[0].severity == "error"


def test_a_json_case_error_names_its_line_column_and_parameter(tmp_path):
    case_file = tmp_path / "bad.json"
    case_file.write_text('{\n  "orbiter": {\n    "C(103)": 25000,\n    "C(999)": 1\n  }\n}\n')
    with pytest.raises(sssp.InputError) as caught:
        sssp.read_case(case_file)
    error = caught.value
    assert (error.file, error.line, error.column) == (str(case_file), 4, 5)
    assert error.parameter == "C"
    assert "subscript outside the dimension C(300)" in error.message


def test_a_dict_case_error_names_the_dict():
    with pytest.raises(sssp.InputError) as caught:
        sssp.read_case({"orbiter": {"C(103)": "heavy"}})
    assert caught.value.file == "<dict>"
    assert caught.value.line == 3
    assert caught.value.parameter == "C(103)"


def test_setting_a_parameter_is_checked_as_the_cli_checks_it(baseline_deck):
    case = sssp.read_case(baseline_deck)
    with pytest.raises(sssp.InputError) as caught:
        case["orbiter.C(1033)"] = 1
    assert caught.value.parameter == "orbiter.C(1033)"
    assert caught.value.file is None and caught.value.line is None
    with pytest.raises(sssp.InputError, match="unknown orbiter parameter 'NCREWS'"):
        case["orbiter.NCREWS"] = 2
    with pytest.raises(sssp.InputError, match="value is not a finite number") as caught:
        case["orbiter.C(103)"] = float("nan")
    assert caught.value.parameter == "orbiter.C(103)"
    with pytest.raises(sssp.InputError, match="expected SCOPE.NAME"):
        case["C(103)"] = 1
    # Whole-case validation: a value the manual does not allow for an option flag.
    with pytest.raises(sssp.InputError) as caught:
        case["synthesis.FIRE"] = 7
    assert caught.value.parameter == "synthesis.FIRE"
    # A refused value leaves the case as it was.
    assert case == sssp.read_case(baseline_deck)


def test_a_title_is_checked_as_a_card_column_title(baseline_deck):
    case = sssp.read_case(baseline_deck)
    case.title = "PAYLOAD 40K"
    assert case.title == "PAYLOAD 40K"
    with pytest.raises(sssp.InputError, match="card columns 2-60"):
        case.title = "x" * 60


def test_a_study_error_names_file_line_column(tmp_path, source_dir):
    study = tmp_path / "bad-study.json"
    study.write_text(
        '{\n  "name": "bad",\n  "base": "%s",\n  "variables": [\n'
        '    {"name": "p", "parameter": "orbiter.C(1033)", "values": [1, 2]}\n  ],\n'
        '  "design": {"type": "grid"}\n}\n' % (source_dir / "studies/decks/baseline-25klb.deck"))
    with pytest.raises(sssp.InputError) as caught:
        sssp.run_study(study, db=tmp_path / "r.sqlite", progress=False)
    error = caught.value
    assert error.file == str(study)
    assert error.line == 5
    assert error.column is not None
    assert not (tmp_path / "r.sqlite").exists()


def test_a_database_that_is_not_one_raises_store_error(tmp_path):
    db = tmp_path / "not-a-db.sqlite"
    db.write_bytes(b"this is not SQLite" * 100)
    with pytest.raises(sssp.StoreError):
        sssp.open(db)
