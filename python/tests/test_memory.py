"""Memory: V layers as numpy arrays, the planner's cost map, memory files."""
import numpy as np
import pytest

import groundhog
from conftest import OFFICE, SHORT


def memory_txt_layers(path):
    """The layers of a memory.txt, parsed as docs/memory-format.md has them: {hour: {(x, y): V}}."""
    layers, current = {}, None
    for line in path.read_text().splitlines():
        words = line.split()
        if not words or words[0].startswith("#"):
            continue
        if words[0] == "layer":
            current = layers.setdefault(int(words[-1]), {})
        elif words[0] == "cell":
            current[(int(words[1]), int(words[2]))] = float(words[3])
    return layers


def test_a_layer_is_rows_by_columns_of_v_as_memory_txt_has_them(office_cli):
    memory = groundhog.load_memory(office_cli / "memory.txt", groundhog.load_scenario(OFFICE, SHORT))
    grid = memory.grid
    layers = memory_txt_layers(office_cli / "memory.txt")
    assert layers
    for hour in range(24):
        a = memory.layer(hour)
        assert a.shape == (grid["rows"], grid["cols"])
        assert a.dtype == np.float64
        want = np.zeros_like(a)
        for (x, y), v in layers.get(hour, {}).items():
            want[y, x] = v
        assert np.array_equal(a, want), hour


def test_the_run_s_memory_is_the_saved_one(office_cli, tmp_path):
    result = groundhog.run(groundhog.load_scenario(OFFICE, SHORT), seed=3, frames=False)
    result.memory.save(tmp_path / "memory.txt")
    assert (tmp_path / "memory.txt").read_bytes() == (office_cli / "memory.txt").read_bytes()


def test_the_cost_map_of_the_thesis_rule_is_its_layer(office_cli):
    memory = groundhog.load_memory(office_cli / "memory.txt", groundhog.load_scenario(OFFICE, SHORT))
    for hour in (8, 12, 15):
        assert np.array_equal(memory.cost_map("Wed", hour + 0.5), memory.layer(hour))


def test_weekday_keyed_layers_need_a_weekday():
    s = groundhog.load_scenario(OFFICE, dict(SHORT, **{"conditioning.keying": "weekday_hour"}))
    memory = groundhog.run(s, seed=3, frames=False).memory
    assert memory.keying == "weekday_hour"
    assert memory.layer(8, "Tue").shape == (40, 78)
    with pytest.raises(ValueError, match="give the weekday"):
        memory.layer(8)


def test_pearce_hall_s_layers_are_its_v_as_its_memory_txt_has_it(tmp_path):
    s = groundhog.load_scenario(OFFICE, dict(SHORT, **{"learning.model": "pearce_hall"}))
    memory = groundhog.run(s, seed=3, frames=False).memory
    memory.save(tmp_path / "memory.txt")
    cues = {}
    layer = None
    for line in (tmp_path / "memory.txt").read_text().splitlines():
        words = line.split()
        if words and words[0] == "layer":
            layer = int(words[1])
        elif words and words[0] == "cue":
            cues[(layer, int(words[2]), int(words[1]))] = float(words[3])
    assert cues
    for hour in sorted({key[0] for key in cues}):
        v = memory.layer(hour)
        assert v.shape == (40, 78)
        held = {(hour, y, x): v[y, x] for y, x in zip(*np.nonzero(v))}
        assert held == {key: value for key, value in cues.items() if key[0] == hour and value > 0.0}
        assert np.array_equal(memory.cost_map("Thu", hour + 0.25), v)


def test_a_model_without_layers_answers_with_its_cost_map():
    s = groundhog.load_scenario(OFFICE, dict(SHORT, **{"learning.model": "decay"}))
    memory = groundhog.run(s, seed=3, frames=False).memory
    assert memory.model == "decay"
    with pytest.raises(ValueError, match="cost_map"):
        memory.layer(12)
    noon = memory.cost_map("Tue", 12.0, day=2)
    assert noon.shape == (40, 78)
    assert noon.min() >= 0.0


def test_cost_map_counts_days_from_1_as_the_outputs_do():
    s = groundhog.load_scenario(OFFICE, dict(SHORT, **{"learning.model": "decay"}))
    memory = groundhog.run(s, seed=3, frames=False).memory
    assert np.array_equal(memory.cost_map("Mon", 12.0), memory.cost_map("Mon", 12.0, day=1))
    with pytest.raises(ValueError, match="1-based"):
        memory.cost_map("Mon", 12.0, day=0)
