"""groundhog.run: the same run as `groundhog run`, its records as arrays."""
import json
import math

import numpy as np
import pytest

import groundhog
from conftest import OFFICE, SHORT, read_csv

# The CSV files' rounding: distances to mm, mean errand time to 0.1 s, path over shortest to 1e-4.
QUANTUM = {"distance_m": 5e-4, "mean_errand_s": 0.05, "path_over_shortest": 5e-5}


def run_office(**options):
    return groundhog.run(groundhog.load_scenario(OFFICE, SHORT), seed=3, frames=False, **options)


def test_the_day_rows_are_those_of_the_clis_days_csv(office_cli):
    days = run_office().days
    rows = read_csv(office_cli / "days.csv")
    assert len(days) == len(rows) == 2
    for got, want in zip(days, rows):
        for name in days.dtype.names:
            if name in QUANTUM:
                if want[name] == "":
                    assert math.isnan(got[name])
                else:
                    assert abs(got[name] - float(want[name])) <= QUANTUM[name] + 1e-12, name
            else:
                assert str(got[name]) == want[name], name


def test_the_events_and_updates_are_those_of_the_clis_files(office_cli):
    result = run_office()
    events = read_csv(office_cli / "events.csv")
    updates = read_csv(office_cli / "updates.csv")
    assert list(result.events["event"]) == [e["event"] for e in events]
    assert list(result.events["cell_x"]) == [int(e["cell_x"]) if e["cell_x"] else -1 for e in events]
    assert list(result.updates["kind"]) == [u["kind"] for u in updates]
    assert np.allclose(result.updates["v_after"], [float(u["v_after"]) for u in updates], atol=5e-7)
    assert list(result.errands["status"]) == [r["status"] for r in read_csv(office_cli / "errands.csv")]


def test_a_run_with_out_writes_the_clis_files(office_cli, tmp_path):
    result = run_office(out=tmp_path / "py")
    assert result.exit_code == 0
    for name in ["days.csv", "events.csv", "updates.csv", "errands.csv", "memory.txt", "evaluation.csv"]:
        assert (tmp_path / "py" / name).read_bytes() == (office_cli / name).read_bytes(), name
    assert len(result.days) == 2


def test_the_tables_are_structured_arrays_with_the_csv_columns():
    result = run_office()
    assert result.days.dtype.names[:3] == ("day", "weekday", "errands")
    assert result.days["weekday"].tolist() == ["Mon", "Tue"]
    assert result.updates.dtype["v_after"] == np.float64
    assert result.events.dtype["cell_x"] == np.int64


def test_a_run_continues_a_memory():
    first = run_office()
    second = groundhog.run(groundhog.load_scenario(OFFICE, SHORT), seed=3, frames=False, memory=first.memory)
    assert second.memory.stored_count >= 1
    assert len(second.updates) > 0
    assert second.updates["v_before"][0] == first.memory.layer(int(second.updates["hour"][0]))[
        second.updates["cell_y"][0], second.updates["cell_x"][0]]


def test_an_empty_table_keeps_its_columns_types():
    s = groundhog.load_scenario(OFFICE, dict(SHORT, **{"learning.model": "none"}))
    updates = groundhog.run(s, days=1, seed=3, frames=False).updates
    assert len(updates) == 0
    assert updates.dtype["v_after"] == np.float64
    assert updates.dtype["kind"].kind == "U"


def test_a_run_with_out_continues_a_memory(tmp_path):
    first = run_office()
    result = groundhog.run(groundhog.load_scenario(OFFICE, SHORT), seed=3, frames=False, memory=first.memory,
                           out=tmp_path / "continued")
    assert result.exit_code == 0
    memory_in = groundhog.run(groundhog.load_scenario(OFFICE, SHORT), seed=3, frames=False, memory=first.memory)
    assert (tmp_path / "continued" / "days.csv").exists()
    assert list(result.updates["v_after"]) == list(memory_in.updates["v_after"])


def test_a_continued_runs_summary_says_a_memory_was_given(tmp_path):
    first = run_office()
    groundhog.run(groundhog.load_scenario(OFFICE, SHORT), seed=3, frames=False, memory=first.memory,
                  out=tmp_path / "continued")
    summary = json.loads((tmp_path / "continued" / "summary.json").read_text())
    assert summary["memory_in"] == "(a groundhog.Memory given to run)"


def test_a_memory_that_does_not_fit_is_told_as_the_memory_with_or_without_out(tmp_path):
    memory = run_office().memory
    corridor = groundhog.load_scenario(OFFICE.parent / "corridor.yaml")
    messages = []
    for out in (None, tmp_path / "refused"):
        with pytest.raises(groundhog.InputError) as caught:
            groundhog.run(corridor, memory=memory, out=out)
        messages.append(str(caught.value))
    assert messages[0] == messages[1]
    assert messages[0].startswith("memory: the memory's grid is 78 x 40 cells")
    assert not (tmp_path / "refused").exists()
