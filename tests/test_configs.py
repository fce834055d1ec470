"""Every shipped config runs on a short horizon: no NaN, no fall, every contract column."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.run import run_config
from repro.traces import BASE_COLUMNS

CONFIGS = sorted((Path(__file__).resolve().parent.parent / "configs").glob("*.yaml"))


@pytest.mark.parametrize("path", CONFIGS, ids=[p.stem for p in CONFIGS])
def test_config_runs_one_second(tmp_path, path):
    cfg = load_config(path, ["duration=1.0"])
    res = run_config(cfg, tmp_path)
    assert res.status == "ok", res.fall_reason
    d = pd.read_csv(tmp_path / "trace.csv")
    assert all(c in d.columns for c in BASE_COLUMNS)
    state = d[[c for c in d.columns if c.startswith(("com_", "q_", "dq_", "tau_", "base_")) and not c.endswith("_des")]]
    assert np.isfinite(state.to_numpy()).all()
