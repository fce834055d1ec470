"""Property (issue 22): any mutation of a config field or a --set value ends in exit 0, 1 or 2, never a
traceback, and writes nothing on exit 2. 50 examples in the fast suite, 500 in the slow one."""
import json
import math
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st
from typer.testing import CliRunner

from repro.config import load_config

ROOT = Path(__file__).resolve().parent.parent
BASE = load_config(ROOT / "configs" / "stand_push.yaml", ["duration=0.01", "sim.loop=python"]).model_dump(mode="json")
SHORT = 0.02  # s: the longest valid duration an example runs (a valid mutation of duration is capped to it)
runner = CliRunner()
EXITS = []  # exit codes seen (to check that the examples reach runs, not only refusals)


def _leaves(node, prefix=""):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, f"{prefix}{k}.")
    elif isinstance(node, list) and node and all(isinstance(v, (int, float)) for v in node):
        yield prefix[:-1]
        for i, v in enumerate(node):
            yield f"{prefix}{i}"
    else:
        yield prefix[:-1]


PATHS = sorted(set(_leaves(BASE)))
SECTIONS = sorted({p.rsplit(".", 1)[0] for p in PATHS if "." in p}) + [""]

numbers = st.one_of(
    st.sampled_from([math.nan, math.inf, -math.inf, 0.0, -0.0, -1.0, 1e300, -1e300, 1e-300, 1e-12, 2.0 ** 63]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-10 ** 20, max_value=10 ** 20))
values = st.one_of(numbers, st.booleans(), st.none(), st.text(max_size=8), st.sampled_from(["inf", "nan", "1e400", "-.inf", "yes"]),
                   st.lists(numbers, max_size=4), st.dictionaries(st.text(max_size=4), numbers, max_size=2))


def _set_value(value) -> str:
    """YAML text for --set that reads back as ``value`` (inf and NaN in YAML's spelling)."""
    if isinstance(value, float) and not math.isfinite(value):
        return ".nan" if math.isnan(value) else (".inf" if value > 0 else "-.inf")
    if isinstance(value, str):
        return value
    return json.dumps(value, allow_nan=False) if not isinstance(value, (list, dict)) else yaml.safe_dump(value, default_flow_style=True).strip()


def _cap(path, value):
    """A valid duration runs at most SHORT seconds, so that every example stays short."""
    if path == "duration" and isinstance(value, (int, float)) and not isinstance(value, bool) and 0 < value < 1e300:
        return min(float(value), SHORT)
    return value


def _put(raw, path, value):
    keys = path.split(".")
    cur = raw
    for k in keys[:-1]:
        cur = cur[int(k)] if isinstance(cur, list) else cur[k]
    if isinstance(cur, list):
        cur[int(keys[-1])] = value
    else:
        cur[keys[-1]] = value


def _delete(raw, path):
    keys = path.split(".")
    cur = raw
    for k in keys[:-1]:
        cur = cur[int(k)] if isinstance(cur, list) else cur[k]
    if isinstance(cur, dict):
        cur.pop(keys[-1], None)


mutation = st.one_of(
    st.tuples(st.just("file"), st.sampled_from(PATHS), values),
    st.tuples(st.just("set"), st.sampled_from(PATHS), values),
    st.tuples(st.just("set"), st.text(alphabet="abcdefghijklmnopqrstuvwxyz._0123456789", min_size=1, max_size=20), values),
    st.tuples(st.just("delete"), st.sampled_from(PATHS), st.none()),
    st.tuples(st.just("extra"), st.sampled_from(SECTIONS), values))


def check_any_mutation_ends_in_0_1_or_2(tmp_path_factory, mutations):
    tmp = tmp_path_factory.mktemp("fuzz")
    raw = json.loads(json.dumps(BASE))
    sets = []
    for kind, path, value in mutations:
        value = _cap(path, value)
        if kind == "file":
            _put(raw, path, value)
        elif kind == "delete":
            _delete(raw, path)
        elif kind == "extra":
            section = raw
            for k in [k for k in path.split(".") if k]:
                section = section[int(k)] if isinstance(section, list) else section[k]
            if isinstance(section, dict):
                section["an_extra_key"] = value
        else:
            sets += ["--set", f"{path}={_set_value(value)}"]
    cfg = tmp / "cfg.yaml"
    cfg.write_text(yaml.safe_dump(raw, allow_unicode=True))
    out = tmp / "out"
    res = runner.invoke(app(), ["run", str(cfg), "--out", str(out), *sets])
    EXITS.append(res.exit_code)
    assert res.exit_code in (0, 1, 2), (res.exit_code, res.output, mutations)
    assert res.exception is None or isinstance(res.exception, SystemExit), (repr(res.exception), mutations)
    assert "Traceback" not in res.output, res.output
    if res.exit_code == 2:
        assert not out.exists(), mutations
        assert len([ln for ln in res.output.strip().splitlines() if ln.strip()]) == 1, res.output
    else:
        assert (out / "trace.csv").is_file() and (out / "meta.json").is_file()
        meta = json.loads((out / "meta.json").read_text(), parse_constant=_not_json)  # strict: no NaN, Infinity
        assert (meta["status"] == "ok") == (res.exit_code == 0)


def _not_json(name):
    raise AssertionError(f"meta.json holds {name}, which strict JSON parsers reject")


def app():
    from repro.cli import app as cli
    return cli


FAST = settings(max_examples=50, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
SLOW = settings(FAST, max_examples=500)


@FAST
@given(st.lists(mutation, min_size=1, max_size=3))
def test_any_mutation_ends_in_exit_0_1_or_2_with_one_line_on_bad_input(tmp_path_factory, mutations):
    check_any_mutation_ends_in_0_1_or_2(tmp_path_factory, mutations)


def test_the_examples_reach_both_refusals_and_runs():
    """Runs after the property above (file order): a mutation suite that only ever met exit 2 would test nothing."""
    if not EXITS:
        pytest.skip("the property test did not run in this session")
    assert 2 in EXITS and (0 in EXITS or 1 in EXITS), EXITS


@pytest.mark.slow
@SLOW
@given(st.lists(mutation, min_size=1, max_size=3))
def test_any_mutation_ends_in_exit_0_1_or_2_at_500_examples(tmp_path_factory, mutations):
    check_any_mutation_ends_in_0_1_or_2(tmp_path_factory, mutations)
