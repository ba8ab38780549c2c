"""groundhog.load_scenario: a scenario read as the command-line tool reads it, bad input as InputError."""
import numpy as np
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


def test_a_scenario_runs_as_it_was_read_whatever_its_file_holds_now(tmp_path):
    path = tmp_path / "corridor.yaml"
    text = (OFFICE.parent / "corridor.yaml").read_text()
    seed = next(line for line in text.splitlines() if line.startswith("seed:"))
    path.write_text(text.replace(seed, "seed: 7"))
    s = groundhog.load_scenario(path)
    path.write_text(text.replace(seed, "seed: 99"))
    assert groundhog.run(s, days=1, frames=False).scenario.seed == 7
    path.unlink()
    assert len(groundhog.run(s, frames=False).days) == s.days


def test_a_yaml_syntax_error_has_its_line_and_column_and_no_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: broken\nrun: {days: [1, 2\n")
    with pytest.raises(groundhog.InputError) as caught:
        groundhog.load_scenario(bad)
    e = caught.value
    assert e.file == str(bad)
    assert isinstance(e.line, int) and isinstance(e.column, int)
    assert e.key is None


def test_a_text_value_stays_a_text_whatever_it_holds():
    with pytest.raises(groundhog.InputError) as caught:
        groundhog.load_scenario(OFFICE, {"name": "a: b"})
    assert caught.value.key == "name"
    assert "folder name" in caught.value.reason


def test_overrides_of_another_shape_are_a_type_error():
    with pytest.raises(TypeError, match="KEY=VALUE"):
        groundhog.load_scenario(OFFICE, "run.days=2")


def test_numpy_numbers_and_arrays_are_override_values_as_python_s_are():
    a = groundhog.load_scenario(OFFICE, {"run.days": np.int64(2), "conditioning.alpha": np.float32(0.5),
                                         "pictures.hours": np.array([8, 12])})
    b = groundhog.load_scenario(OFFICE, {"run.days": 2, "conditioning.alpha": 0.5, "pictures.hours": [8, 12]})
    assert a.days == 2
    assert a.resolved.split("\n", 1)[1] == b.resolved.split("\n", 1)[1]
