"""The evaluation studies' machinery (repro.evaluation, repro.studies' shift keys): the 50 % impulse, the map's
direction and impulse read back from the force vectors, and a shift that moves every push of a schedule."""
import json

import numpy as np
import pandas as pd
import pytest

from repro.errors import ConfigError
from repro.evaluation import half_survival_impulse, push_map_table, thresholds
from repro.run import REPO_ROOT
from repro.studies import expand_grid, load_study, study_cells

PUSH_WALKING = REPO_ROOT / "configs" / "push_walking.yaml"


def test_half_survival_impulse_interpolates_the_first_drop_below_half():
    j, how = half_survival_impulse(np.array([25, 50, 75, 100]), np.array([1.0, 0.75, 0.25, 0.0]))
    assert how == "interpolated" and j == pytest.approx(62.5)  # 0.75 -> 0.25 between 50 and 75 N s: halfway
    j, how = half_survival_impulse(np.array([75, 25, 50]), np.array([0.0, 1.0, 0.5]))  # unsorted; 0.5 counts as held
    assert j == pytest.approx(50.0) and how == "interpolated"


def test_half_survival_impulse_says_when_the_grid_does_not_straddle_half():
    assert half_survival_impulse(np.array([25, 50]), np.array([1.0, 0.875])) == (50.0, "not reached (>= 50 N s)")
    assert half_survival_impulse(np.array([25, 50]), np.array([0.25, 0.0])) == (25.0, "below the grid (< 25 N s)")


def test_the_map_reads_direction_and_impulse_back_from_the_force():
    forces = [[0.0, 1000.0, 0.0], [0.0, 1000.0, 0.0], [-353.6, -353.6, 0.0], [-353.6, -353.6, 0.0]]
    df = pd.DataFrame({"scenario.pushes.0.force": [json.dumps(f) for f in forces], "survived": [1, 0, 1, 1]})
    t = push_map_table(df)
    assert t.direction.tolist() == [90.0, 225.0] and t.impulse.tolist() == pytest.approx([100.0, 50.0], abs=0.01)
    assert t.rate.tolist() == [0.5, 1.0]
    assert thresholds(t).how.tolist() == ["not reached (>= 100 N s)", "not reached (>= 50 N s)"]


def test_a_shift_key_moves_every_push_of_the_schedule():
    cells = expand_grid(PUSH_WALKING, {"scenario.pushes.*.start+": [0.0, 0.035]})
    starts = [[p.start for p in c.config.scenario.pushes] for c in cells]
    assert starts[0] == [4.0, 7.0, 10.0, 13.0, 16.0]
    assert starts[1] == pytest.approx([4.035, 7.035, 10.035, 13.035, 16.035], abs=1e-12)
    assert [c.params for c in cells] == [{"scenario.pushes.*.start+": 0.0}, {"scenario.pushes.*.start+": 0.035}]
    assert all(p.force == q.force for p, q in zip(cells[0].config.scenario.pushes, cells[1].config.scenario.pushes))


@pytest.mark.parametrize("key,value,match", [("scenario.pushes.*.force+", 0.1, "is not a number to shift"),
                                             ("scenario.stride.*.x+", 0.1, "is not a non-empty list"),
                                             ("scenario.pushes.*.start+", "late", "is not a number")])
def test_a_bad_shift_key_is_a_config_error(key, value, match):
    with pytest.raises(ConfigError, match=match):
        expand_grid(PUSH_WALKING, {key: [value]})


@pytest.mark.parametrize("name,cells", [("push_offsets", 16), ("speed_reference", 24), ("push_map_walking", 384),
                                        ("push_map_walking_stepping", 384),
                                        ("push_phase_speed_walking", 8)])
def test_the_evaluation_studies_have_their_grids(name, cells):
    assert len(study_cells(load_study(REPO_ROOT / "configs" / "studies" / f"{name}.yaml"))) == cells


def test_the_wilson_interval_has_its_textbook_values_and_bounds():
    from repro.robustness import wilson  # the robustness studies' interval, which the evaluation's counts use too

    lo, hi = wilson(5, 16)  # p = 0.3125: (p + 1.96^2/32 -+ 1.96 sqrt(p q / 16 + 1.96^2 / 1024)) / (1 + 1.96^2 / 16)
    assert (lo, hi) == pytest.approx((0.1416, 0.5560), abs=1e-4)
    assert wilson(0, 16)[0] == 0.0 and wilson(0, 16)[1] == pytest.approx(0.1936, abs=1e-4)  # not the point 0
    for n in (2, 8, 12, 16, 20, 100):
        for k in range(n + 1):
            lo, hi = wilson(k, n)
            assert 0.0 <= lo <= k / n <= hi <= 1.0 and hi - lo > 0.0  # contains the rate, never a point
            assert (lo, hi) == pytest.approx(tuple(1.0 - x for x in reversed(wilson(n - k, n))))  # fails <-> survives
    assert wilson(5, 160)[1] - wilson(5, 160)[0] < wilson(5, 16)[1] - wilson(5, 16)[0]  # more cells, narrower


def test_the_evaluation_section_sets_the_two_gaits_side_by_side(tmp_path):
    from repro.evaluation import evaluation_section

    off = [0.0, 0.035]
    pd.DataFrame({"scenario.pushes.*.start+": off, "status": ["ok", "fell"], "t_end": [19.0, 7.5],
                  "survived": [1, 0]}).to_csv(tmp_path / "push_offsets_stepping.csv", index=False)
    pd.DataFrame({"scenario.pushes.*.start+": off[::-1], "status": ["fell", "fell"], "t_end": [4.3, 4.8],
                  "survived": [0, 0]}).to_csv(tmp_path / "push_offsets.csv", index=False)
    text = "\n".join(evaluation_section(tmp_path, data_dir=tmp_path, figures_dir=tmp_path / "fig"))
    assert "SWC 0/2 (0-66 %), stepping layer 1/2 (9-91 %)" in text
    # each offset's row holds both gaits' runs at that offset, whatever the files' order
    assert "| 0.000 | fell, 4.8, 0 | ok, 19, 5 |" in text and "| 0.035 | fell, 4.3, 0 | fell, 7.5, 1 |" in text


def test_the_speed_map_marks_each_cell_by_the_speed_rule(tmp_path):
    """push_phase_speed_map_stepping's grid: a run that walks the 12 s off the speed is not a pass, a fall is marked
    as one, and each speed's passes are counted over its own instants only."""
    from repro.evaluation import evaluation_section

    pd.DataFrame({"scenario.speed": [0.5, 0.5, 1.0, 1.0], "scenario.pushes.0.start": [4.0, 4.04, 4.0, 4.04],
                  "status": ["ok", "fell", "ok", "ok"], "t_end": [12.0, 5.5, 12.0, 12.0],
                  "mean_forward_com_speed_over_the_last_2_s_m_s": [0.55, -1.2, 1.05, 0.85],
                  "survived": [1, 0, 1, 1]}).to_csv(tmp_path / "push_phase_speed_map_stepping.csv", index=False)
    text = "\n".join(evaluation_section(tmp_path, data_dir=tmp_path, figures_dir=tmp_path / "fig"))
    assert "**Passed 2 of 4** (3 survived)" in text
    assert "| 0.5 | P | f | 1/2 (9-91 %) |" in text
    assert "| 1 | P | s | 1/2 (9-91 %) |" in text  # 0.85 m/s asked 1.0: survived, off the speed
