"""Typed schema of ``configs/*.yaml``: one section per controller layer, unknown keys rejected.

The shared sections are ``repro.schema``'s; each scenario's section (``scenario.type`` names it) is
its module's in ``repro.scenarios`` (``REGISTRY``). Every numeric field states its unit in its
description; a bad value produces one line such as
``configs/squat.yaml: controller.com.kp_z = -50: must be > 0 [N/m]`` (a ConfigError, exit 2).
Defaults are the paper's values (Sec. V-A) wherever the paper gives one.
"""
from __future__ import annotations

import copy
import typing
from pathlib import Path
from typing import Annotated, Union

import yaml
from pydantic import BaseModel, Field, ValidationError

from repro.errors import ConfigError
from repro.scenarios import REGISTRY
from repro.schema import (F, ContactCfg, ControllerCfg, InitialCfg, PerturbCfg, QpCfg, Section, SimCfg,  # noqa: F401
                          SteppingCfg, _numeric, delay_ticks)

SCENARIOS = {t: e.schema for t, e in REGISTRY.items()}  # scenario.type -> its config section
ScenarioCfg = Annotated[Union[tuple(SCENARIOS.values())], Field(discriminator="type")]


MAX_DURATION = 3600.0  # s: an hour of simulated time (the longest shipped config runs 22 s)


class Config(Section):
    name: str = F(..., "config name, also the reference trace's name")
    description: str = F("", "one line on what paper figure it reproduces")
    model: str = F("model_i", "model name or URDF path")
    duration: float = F(..., "s", gt=0, le=MAX_DURATION)
    sim: SimCfg = SimCfg()
    initial: InitialCfg = InitialCfg()
    controller: ControllerCfg = ControllerCfg()
    scenario: ScenarioCfg
    perturb: PerturbCfg = PerturbCfg()
    seed: int = F(0, "seed of every random draw of the perturbations (numpy Generators, repro.sim.perturb)", ge=0)



def _models_in(annotation) -> list[type[BaseModel]]:
    """The config sections an annotation holds (a section, a list of them, optionally None)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [m for a in typing.get_args(annotation) for m in _models_in(a)]


def boolean_numbers(raw, model: type[BaseModel] = None, path: str = "") -> tuple[str, object] | None:
    """The first (dotted path, value) where the raw mapping gives a boolean for a number field, or None.

    YAML reads ``true`` as a boolean, which pydantic would take as 1.0; a number field never
    means a switch, so it is bad input (``_numeric``). Walks the sections the schema knows.
    """
    model = model or Config
    if not isinstance(raw, dict):
        return None
    kind = raw["scenario"].get("type") if model is Config and isinstance(raw.get("scenario"), dict) else None
    if isinstance(kind, str) and kind in SCENARIOS:
        hit = boolean_numbers(raw["scenario"], SCENARIOS[raw["scenario"]["type"]], "scenario.")
        if hit is not None:
            return hit
    for key, value in raw.items():
        info = model.model_fields.get(key) if isinstance(key, str) else None
        if info is None or (model is Config and key == "scenario"):
            continue
        where = f"{path}{key}"
        if _numeric(info.annotation):
            if isinstance(value, bool):
                return where, value
            if isinstance(value, list):
                for i, v in enumerate(value):
                    if isinstance(v, bool):
                        return f"{where}.{i}", v
        for sub in _models_in(info.annotation):
            items = value if isinstance(value, list) else [value]
            for i, item in enumerate(items):
                hit = boolean_numbers(item, sub, f"{where}.{i}." if isinstance(value, list) else f"{where}.")
                if hit is not None:
                    return hit
    return None


def _unit_of(loc: tuple) -> str:
    """The unit recorded for a field path (the scenario tag already removed), or ''."""
    cur: type[BaseModel] | None = Config
    info = None
    for i, key in enumerate(loc):
        if cur is None or key not in cur.model_fields:
            return ""
        info = cur.model_fields[key]
        ann = info.annotation
        cur = ann if isinstance(ann, type) and issubclass(ann, BaseModel) else None
        if key == "scenario" and i == 0:
            cur = None  # resolved by the caller
    return f" [{info.description}]" if info is not None and info.description else ""


def _format_error(source: str, err: ValidationError) -> str:
    e = err.errors()[0]
    loc = list(e["loc"])
    unit = ""
    if len(loc) >= 2 and loc[0] == "scenario" and loc[1] in SCENARIOS:
        model = SCENARIOS[loc.pop(1)]
        if len(loc) == 2 and loc[1] in model.model_fields:
            d = model.model_fields[loc[1]].description
            unit = f" [{d}]" if d else ""
    else:
        unit = _unit_of(tuple(loc))
    path = ".".join(str(x) for x in loc)
    if e["type"] == "extra_forbidden":
        return f"{source}: {path}: unknown key"
    if e["type"] == "missing":
        return f"{source}: {path}: required field is missing"
    if e["type"].startswith("union_tag"):
        tag = (e.get("ctx") or {}).get("tag", e.get("input"))
        return f"{source}: {path}.type = {tag!r}: not a scenario type (known: {', '.join(SCENARIOS)})"
    if e["type"] == "model_type":  # a section given as a value
        return f"{source}: {path} = {e.get('input')!r}: must be a section of keys, not a value"
    return f"{source}: {path} = {e.get('input')!r}: {e['msg'].lower()}{unit}"


def set_path(raw: dict, dotted: str, value, source: str) -> None:
    """Apply one ``--set a.b.c=value`` override to the raw config mapping.

    A number indexes a list already in the file: ``scenario.pushes.0.force.1=500``.
    """
    keys = dotted.split(".")
    cur = raw
    for k in keys[:-1]:
        if isinstance(cur, list):
            cur = cur[_list_index(cur, k, dotted, source)]
            continue
        nxt = cur.setdefault(k, {})
        if not isinstance(nxt, (dict, list)):
            raise ConfigError(f"{source}: --set {dotted}: '{k}' is not a section")
        cur = nxt
    if isinstance(cur, list):
        cur[_list_index(cur, keys[-1], dotted, source)] = value
    else:
        cur[keys[-1]] = value


def _list_index(items: list, key: str, dotted: str, source: str) -> int:
    if not key.isdigit() or int(key) >= len(items):
        raise ConfigError(f"{source}: --set {dotted}: '{key}' is not an index of a list of {len(items)} items")
    return int(key)


def yaml_load(text: str):
    """``yaml.safe_load`` on libyaml's parser (``CSafeLoader``, the same constructors; 10 x faster) when PyYAML has it."""
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def parse_overrides(pairs: list[str], source: str) -> list[tuple[str, object]]:
    out = []
    for p in pairs or []:
        if "=" not in p:
            raise ConfigError(f"{source}: --set {p!r}: expected key.path=value")
        k, v = p.split("=", 1)
        try:
            out.append((k.strip(), yaml.safe_load(v)))
        except yaml.YAMLError:
            raise ConfigError(f"{source}: --set {p!r}: value is not valid YAML") from None
    return out


def load_config(path: str | Path, overrides: list[str] | None = None) -> Config:
    """Read, override and validate a config; raises ConfigError naming the file and field."""
    path = Path(path)
    source = str(path)
    if not path.is_file():
        raise ConfigError(f"{source}: config file not found")
    try:
        raw = yaml_load(path.read_text())
    except yaml.YAMLError as exc:
        line = getattr(getattr(exc, "problem_mark", None), "line", None)
        where = f" (line {line + 1})" if line is not None else ""
        raise ConfigError(f"{source}: not valid YAML{where}") from None
    if not isinstance(raw, dict):
        raise ConfigError(f"{source}: top level must be a mapping")
    return config_from_dict(raw, source, overrides)


def config_from_dict(raw: dict, source: str = "<config>", overrides: list[str] | None = None) -> Config:
    raw = copy.deepcopy(raw)
    for key, value in parse_overrides(overrides or [], source):
        set_path(raw, key, value, source)
    hit = boolean_numbers(raw)
    if hit is not None:
        raise ConfigError(f"{source}: {hit[0]} = {hit[1]!r}: must be a number, not a boolean")
    try:
        cfg = Config.model_validate(raw)
    except ValidationError as err:
        raise ConfigError(_format_error(source, err)) from None
    _check_periods(cfg, source)
    _check_delay(cfg, source)
    pel = cfg.controller.pelvis
    if pel.excess != "none" and not pel.sole_bound:
        raise ConfigError(f"{source}: controller.pelvis.excess = {pel.excess}: needs controller.pelvis.sole_bound = true "
                          "(the excess is the moment the bound leaves out)")
    ab, dmp = cfg.controller.ankle_bound, cfg.controller.damping
    bounded = ab.enabled or cfg.controller.yaw.sole_bound  # both ankle bounds count the damper ankle_bound.damper says
    if bounded and dmp.ankle_feedforward == "all" and dmp.ankle_model > 0 and ab.damper != dmp.ankle_model:
        raise ConfigError(f"{source}: controller.ankle_bound.damper = {ab.damper:g}: with controller.damping.ankle_feedforward"
                          f" = all needs {dmp.ankle_model:g}, controller.damping.ankle_model (the damper the feed-forward"
                          " cancels; not counted, the feed-forward reads as a moment off the sole)")
    check = REGISTRY[cfg.scenario.type].check
    reason = check(cfg) if check is not None else None
    if reason is not None:
        raise ConfigError(f"{source}: {reason}")
    if cfg.sim.loop == "compiled":
        from repro.fast import unsupported_reason
        reason = unsupported_reason(cfg)
        if reason is not None:
            raise ConfigError(f"{source}: sim.loop = compiled does not support {reason}; use sim.loop: python")
    return cfg


def _check_delay(cfg: "Config", source: str) -> None:
    """A ConfigError when ``perturb.delay`` is not a whole number of control periods."""
    d, T = cfg.perturb.delay, cfg.sim.control_period
    if delay_ticks(d, T) is None:
        raise ConfigError(f"{source}: perturb.delay = {d:g}: must be a whole multiple of sim.control_period = {T:g} s")


def _check_periods(cfg: "Config", source: str) -> None:
    """A control or log period must be a whole number of physics steps (never rounded in silence).

    The loops advance in physics steps and act every round(period / step) of them, so a period
    between two multiples would run at another period than the config says.
    """
    dt = cfg.sim.physics_step
    for key in ("control_period", "log_period"):
        period = getattr(cfg.sim, key)
        n = round(period / dt)
        if n < 1 or abs(n * dt - period) > 1e-9 * max(period, dt):
            lo = max(1, int(period // dt))
            near = f"the shortest is {dt:g} s" if period < dt else f"the nearest are {lo * dt:g} s and {(lo + 1) * dt:g} s"
            raise ConfigError(f"{source}: sim.{key} = {period:g}: must be a whole multiple of sim.physics_step = "
                              f"{dt:g} s ({near})")

