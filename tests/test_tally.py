"""repro.tally: a search's count per candidate, with the evaluation's pass rules."""
from __future__ import annotations

import pandas as pd
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.tally import cell_passes, tally

runner = CliRunner()
SPEED = "mean_forward_com_speed_over_the_last_2_s_m_s"


def _speed_table():
    """Two candidates (gain 1, 2) x three speed cells: within 0.1 m/s, 0.11 m/s off, fallen."""
    rows = []
    for gain, walked in ((1.0, (1.09, 0.89, 1.2)), (2.0, (1.0, 1.0, 1.0))):
        for speed, v, status in zip((1.0, 1.0, 1.2), walked, ("ok", "ok", "fell")):
            rows.append({"controller.g": gain, "scenario.speed": speed, "cell_id": f"{gain}{speed}{v}",
                         "status": status, "t_end": 12.0 if status == "ok" else 5.0, SPEED: v})
    return pd.DataFrame(rows)


def test_speed_cells_pass_within_a_tenth_of_a_metre_per_second_and_only_when_walked_to_the_end():
    d = cell_passes(_speed_table())
    assert d.passed.tolist() == [True, False, False, True, True, False]  # 0.09 off passes, 0.11 off and a fall do not
    t = tally({"s": _speed_table()})
    assert t["s passed"].tolist() == [1, 2] and t["s cells"].tolist() == [3, 3] and t["total"].tolist() == [1, 2]


def test_schedule_cells_count_the_pushes_survived_shifted_by_the_offset():
    """Pushes at 4 and 7 s, 0.1 s long: at offset 0.2 a run that falls at 8.29 s took push 1 only (its second needs
    7.2 + 0.1 + 1.0 = 8.3 s); at 8.3 s both; a finished run all of them."""
    schedule = [(4.0, 0.1), (7.0, 0.1)]
    d = pd.DataFrame({"scenario.stepping.k": [1, 1, 2], "scenario.pushes.*.start+": [0.2, 0.2, 0.2],
                      "cell_id": ["a", "b", "c"], "status": ["fell", "ok", "fell"], "t_end": [8.29, 19.0, 8.3]})
    out = cell_passes(d, schedule)
    assert out.pushes.tolist() == [1, 2, 2] and out.passed.tolist() == [False, True, False]
    t = tally({"sched": d}, {"sched": schedule})
    assert t["sched passed"].tolist() == [1, 0] and t["sched pushes"].tolist() == [3, 2]
    with pytest.raises(ValueError, match="needs its base config's pushes"):
        cell_passes(d)


def test_studies_tallied_together_sweep_the_same_candidates_and_their_passes_add_up():
    a, b = _speed_table(), _speed_table().rename(columns={"controller.g": "controller.h"})
    with pytest.raises(ValueError, match=r"b: sweeps \['controller.h'\]"):
        tally({"a": a, "b": b})
    assert tally({"a": a, "a2": _speed_table()})["total"].tolist() == [2, 4]


def test_cli_tally_recounts_a_committed_search_and_refuses_an_unknown_one():
    """yaw_bound_schedule_search's committed results: 4 schedules and 38 pushes off, 3 and 39 on (docs/walking.md,
    counted there by hand before this command existed)."""
    res = runner.invoke(app, ["tally", "yaw_bound_schedule_search"])
    assert res.exit_code == 0, res.output
    assert "| False | 4 | 16 | 38 | 4 |" in res.output and "| True | 3 | 16 | 39 | 3 |" in res.output
    res = runner.invoke(app, ["tally", "no_such_study"])
    assert res.exit_code == 2 and "no_such_study: no such study results" in res.output


def test_sign_test_is_the_binomial_tail():
    """Hand values: P(X >= 2 | n = 3) = 4/8; P(X >= 3 | n = 3) = 1/8; P(X >= 14 | n = 18) = (C(18,14) + ... + C(18,18))
    / 2^18 = (3060 + 816 + 153 + 18 + 1) / 262144; no differing cell gives 1."""
    from repro.tally import sign_test
    assert sign_test(2, 1) == 0.5 and sign_test(3, 0) == 0.125 and sign_test(0, 0) == 1.0
    assert sign_test(14, 4) == pytest.approx(4048 / 262144, rel=1e-12)
    assert sign_test(0, 3) == 1.0


def test_paired_tally_counts_cell_by_cell_against_the_reference():
    """Two candidates over five schedule offsets: the reference walks offsets 1, 2 and 5 to the end, the other 1, 3, 4
    and 5; against the reference it wins at 3 and 4 and loses at 2 (p = 0.5); a third candidate missing one offset is
    refused, and so is an unknown reference."""
    from repro.tally import paired
    offs = [0.1, 0.2, 0.3, 0.4, 0.5]
    ref, other = ["ok", "ok", "fell", "fell", "ok"], ["ok", "fell", "ok", "ok", "ok"]
    d = pd.DataFrame({"candidate": ["base"] * 5 + ["new"] * 5, "scenario.pushes.*.start+": offs * 2,
                      "cell_id": [f"c{i}" for i in range(10)], "status": ref + other,
                      "t_end": [19.0 if s == "ok" else 5.0 for s in ref + other]})
    t = paired({"s": d}, "base", {"s": [(4.0, 0.1)]})
    assert t.loc["new"].tolist() == [2, 1, 0.5] and t.loc["base"].tolist() == [0, 0, 1.0]
    with pytest.raises(ValueError, match="no candidate 'nope'"):
        paired({"s": d}, "nope", {"s": [(4.0, 0.1)]})
    with pytest.raises(ValueError, match="cells that 'base' has not"):
        paired({"s": d[d.cell_id != "c4"]}, "base", {"s": [(4.0, 0.1)]})
    with pytest.raises(ValueError, match="needs a cell key"):  # no offsets, speeds or push instants to pair cells by
        paired({"s": d.drop(columns="scenario.pushes.*.start+")}, "base")


def test_cli_tally_against_gives_the_held_out_sign_test():
    """outward_offsets_stepping's committed results against the shipped gait: 14 offsets won, 4 lost, p = 0.0154
    (docs/walking.md, counted there before this option existed); an unknown reference exits 2."""
    res = runner.invoke(app, ["tally", "outward_offsets_stepping", "--against", "shipped"])
    assert res.exit_code == 0, res.output
    assert "| low_com_short_lift_outward | 14 | 4 | 0.01544 |" in res.output
    res = runner.invoke(app, ["tally", "outward_offsets_stepping", "--against", "nope"])
    assert res.exit_code == 2 and "no candidate 'nope'" in res.output
