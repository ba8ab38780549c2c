"""groundhog.load_scenario: a scenario read as the command-line tool reads it, bad input as InputError."""
import pytest

import groundhog
from conftest import OFFICE


def test_loads_a_scenario_with_its_grid():
    s = groundhog.load_scenario(OFFICE)
    assert s.name == "office_week"
    assert s.days == 5
    assert s.grid == {"origin_x": -0.4, "origin_y": -0.4, "cell_size_m": 0.4, "cols": 78, "rows": 40}
    assert "dock" in s.places


def test_overrides_as_a_mapping_or_as_set_texts_are_the_same():
    a = groundhog.load_scenario(OFFICE, {"run.days": 2, "conditioning.alpha": 0.5, "pictures.learning_curve": False})
    b = groundhog.load_scenario(OFFICE, ["run.days=2", "conditioning.alpha=0.5", "pictures.learning_curve=false"])
    assert a.days == 2
    assert a.resolved.split("\n", 1)[1] == b.resolved.split("\n", 1)[1]


def test_a_bad_key_in_a_file_names_its_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    # The office week moved here, its paths made absolute, and a misspelt key at its end.
    text = OFFICE.read_text().replace("../assets/", str(OFFICE.parent.parent / "assets") + "/")
    text += "learnin: {model: decay}\n"
    bad.write_text(text)
    with pytest.raises(groundhog.InputError) as caught:
        groundhog.load_scenario(bad)
    e = caught.value
    assert isinstance(e, ValueError)
    assert e.file == str(bad)
    assert e.line == len(text.splitlines())
    assert e.column == 1
    assert e.key == "learnin"
    assert "unknown key" in e.reason


def test_a_bad_override_names_its_key():
    with pytest.raises(groundhog.InputError) as caught:
        groundhog.load_scenario(OFFICE, {"conditioning.alpha": 3})
    assert caught.value.key == "conditioning.alpha"
    assert "must be in (0, 1]" in caught.value.reason


def test_a_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(groundhog.InputError) as caught:
        groundhog.load_scenario(tmp_path / "none.yaml")
    assert "none.yaml" in str(caught.value)
