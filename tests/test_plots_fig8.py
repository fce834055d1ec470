"""Fig. 8 (squat on model II) and the squat contact-model comparison, drawn from short runs."""
from pathlib import Path

import pandas as pd
import pytest

from repro.config import load_config
from repro.errors import ReproError
from repro.scenarios import figures

FIGURES = figures()
from repro.plots.contact_models import fig_squat_contact_models
from repro.plots.fig8 import fig8_squat_full_body
from repro.run import run_config

CONFIGS = Path(__file__).resolve().parent.parent / "configs"
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("fig8")
    run_config(load_config(CONFIGS / "squat_full_body.yaml", ["duration=0.6"]), root / "dart")
    run_config(load_config(CONFIGS / "squat.yaml", ["duration=0.4"]), root / "springs")
    return root


def test_fig8_is_registered_and_drawn(runs, tmp_path):
    assert FIGURES["squat_full_body"] is not None
    (path,) = FIGURES["squat_full_body"](runs / "dart", tmp_path)
    assert path.name == "fig8_squat_full_body.png" and path.read_bytes()[:8] == PNG


def test_fig8_needs_the_arms(runs, tmp_path):
    src = runs / "dart"
    d = pd.read_csv(src / "trace.csv")
    (tmp_path / "run").mkdir()
    d.drop(columns=[c for c in d.columns if "shoulder" in c]).to_csv(tmp_path / "run" / "trace.csv", index=False)
    (tmp_path / "run" / "meta.json").write_text((src / "meta.json").read_text())
    with pytest.raises(ReproError, match="arm joints"):
        fig8_squat_full_body(tmp_path / "run", tmp_path)


def test_contact_model_comparison_needs_one_run_of_each(runs, tmp_path):
    (path,) = fig_squat_contact_models(runs / "springs", runs / "dart", tmp_path)
    assert path.name == "squat_contact_models.png" and path.read_bytes()[:8] == PNG
    with pytest.raises(ReproError, match="one corner_springs run and one dart run"):
        fig_squat_contact_models(runs / "dart", runs / "dart", tmp_path)
