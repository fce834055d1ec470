"""What a parameter study runs: grids of config overrides, study files, and the cells they expand to.

A *grid* maps dotted config paths (the keys ``--set`` takes, e.g. ``controller.com.kp_z``) to
lists of values; its cells are the cartesian product. Every cell is validated by
``repro.config.load_config`` before anything runs, so a bad key or value is a ConfigError
(exit 2) naming the grid key. A cell is identified by the hash of its fully resolved config
(``repro.run.config_hash``), so two sweeps that reach the same config share the result.

A *study* (``configs/studies/*.yaml``) names a base config, fixed overrides, the grid, the
number of seeds and the metric and axes of its figure; see docs/sweeps.md. Its ``candidates`` are named
sets of overrides swept as one grid axis, ``candidate`` (each cell takes one whole set), so that a study can
compare changes of different fields one at a time, which a cartesian grid cannot.
"""
from __future__ import annotations

import itertools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from repro.config import SCENARIOS, Config, load_config, yaml_load
from repro.errors import ConfigError
from repro.run import config_hash

REPO_ROOT = Path(__file__).resolve().parent.parent
CELL_ID_LENGTH = 12  # hex digits of the config sha256 used as the cell folder name
SEED_KEY = "seed"  # the grid axis --seeds adds
CANDIDATE_KEY = "candidate"  # the grid axis of a study's named override sets (``Study.candidates``)


@dataclass(frozen=True)
class Cell:
    """One point of a grid: its parameter values (as validated), resolved config and id."""

    params: dict[str, Any]  # dotted key -> value read back from the validated config
    config: Config
    sha256: str

    @property
    def id(self) -> str:
        return self.sha256[:CELL_ID_LENGTH]


class Study(BaseModel):
    """A study file: which config to sweep, over what, and what its figure shows."""

    model_config = ConfigDict(extra="forbid")

    name: str = Field(..., description="study name, also the figure's file name")
    description: str = Field("", description="one line on the question the study answers")
    base: str = Field(..., description="base config, relative to the repository root")
    set: dict[str, Any] = Field(default_factory=dict, description="fixed overrides applied to every cell")
    grid: dict[str, list[Any]] = Field(..., min_length=1, description="dotted key -> values")
    candidates: dict[str, dict[str, Any]] = Field(
        default_factory=dict, description="name -> {dotted key: value}: named override sets swept as the grid axis "
        "'candidate' (first, unless the grid lists it), each cell taking one whole set ({} is the base config)")
    seeds: int = Field(1, ge=1, description="number of seeds per cell (needs a seed field)")
    metric: str = Field(..., description="results.csv column the figure shows")
    x: str = Field(..., description="grid key on the figure's x axis")
    y: str | None = Field(None, description="grid key on the y axis (a heat map), or none (a line plot)")
    figure: str | None = Field(None, description="figure path relative to the repository root")
    labels: dict[str, str] = Field(default_factory=dict, description="axis label of a key or metric, with its unit")
    mark: dict[str, Any] = Field(default_factory=dict, description="a cell to outline on the figure, e.g. the paper's values")
    controller: str | None = Field(None, description="MODULE:NAME of another controller run in every cell (repro.control.custom); none: the paper's")

    def base_path(self) -> Path:
        p = Path(self.base)
        return p if p.is_absolute() else REPO_ROOT / p

    def figure_path(self) -> Path:
        p = Path(self.figure or f"figures/studies/{self.name}.png")
        return p if p.is_absolute() else REPO_ROOT / p


def is_study_file(path: str | Path) -> bool:
    """True when the YAML file is a study (it has a top-level ``base``), not a run config."""
    try:
        raw = yaml_load(Path(path).read_text())
    except (OSError, yaml.YAMLError):
        return False
    return isinstance(raw, dict) and "base" in raw


def load_study(path: str | Path) -> Study:
    """Read and validate a study file; raises ConfigError naming the file and field."""
    source = str(path)
    try:
        raw = yaml_load(Path(path).read_text())
    except OSError:
        raise ConfigError(f"{source}: study file not found") from None
    except yaml.YAMLError:
        raise ConfigError(f"{source}: not valid YAML") from None
    try:
        study = Study.model_validate(raw)
    except ValidationError as err:
        e = err.errors()[0]
        where = ".".join(str(x) for x in e["loc"])
        raise ConfigError(f"{source}: {where}: {e['msg'].lower()}") from None
    if study.candidates:
        if CANDIDATE_KEY not in study.grid:
            study.grid = {CANDIDATE_KEY: list(study.candidates), **study.grid}
        for name in study.grid[CANDIDATE_KEY]:
            if name not in study.candidates:
                raise ConfigError(f"{source}: grid.{CANDIDATE_KEY}: {name!r} is not one of the candidates "
                                  f"({', '.join(study.candidates)})")
        for name, overrides in study.candidates.items():
            for key in overrides:
                if key in study.grid:
                    raise ConfigError(f"{source}: candidates.{name}.{key}: also a grid key")
    elif CANDIDATE_KEY in study.grid:
        raise ConfigError(f"{source}: grid.{CANDIDATE_KEY}: the study names no candidates")
    for axis in (study.x, study.y):
        if axis is not None and axis not in study.grid and not (axis == SEED_KEY and study.seeds > 1):
            raise ConfigError(f"{source}: axis {axis!r} is not a grid key (grid: {', '.join(study.grid)})")
    return study


def _split_values(text: str) -> list[str]:
    """Split ``v1,v2,[a,b],"c,d"`` at the commas outside brackets and quotes."""
    parts, depth, quote, cur = [], 0, None, ""
    for ch in text:
        if quote:
            quote = None if ch == quote else quote
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(cur)
            cur = ""
            continue
        cur += ch
    parts.append(cur)
    return [p.strip() for p in parts]


def parse_grid(options: list[str], source: str) -> dict[str, list[Any]]:
    """``["a.b=1,2", "c=x,y"]`` -> ``{"a.b": [1, 2], "c": ["x", "y"]}``; values read as YAML."""
    grid: dict[str, list[Any]] = {}
    for opt in options or []:
        if "=" not in opt:
            raise ConfigError(f"{source}: --grid {opt!r}: expected key.path=v1,v2,...")
        key, text = (s.strip() for s in opt.split("=", 1))
        if key in grid:
            raise ConfigError(f"{source}: --grid {key}: given twice")
        values = []
        for v in _split_values(text):
            if v == "":
                raise ConfigError(f"{source}: --grid {opt!r}: empty value")
            try:
                values.append(yaml_load(v))
            except yaml.YAMLError:
                raise ConfigError(f"{source}: --grid {key}: value {v!r} is not valid YAML") from None
        grid[key] = values
    return grid


def seed_path(cfg: Config) -> str | None:
    """The dotted path of the config's seed field (top level, or the scenario's), or None."""
    if "seed" in Config.model_fields:
        return "seed"
    if "seed" in SCENARIOS[cfg.scenario.type].model_fields:
        return "scenario.seed"
    return None


def _lookup(dumped: dict, dotted: str) -> Any:
    """The value at a dotted path; a number indexes a list (``scenario.pushes.0.force.1``)."""
    cur: Any = dumped
    for k in dotted.split("."):
        cur = cur[int(k)] if isinstance(cur, list) else cur[k]
    return cur


def _override(key: str, value: Any) -> str:
    """A ``--set`` string that YAML reads back as ``value`` (JSON is a subset of YAML)."""
    return f"{key}={json.dumps(value)}"


SHIFT = "+"  # a grid key ending in it adds its value to the base config's number(s) at that path
WILDCARD = "*"  # in a shift key, every element of a list (``scenario.pushes.*.start+``)


def _shift_paths(dumped: dict, dotted: str, source: str) -> list[str]:
    """The concrete dotted paths of a shift key's path (``*`` expanded over the base config's list), each a number."""
    paths = [""]
    for part in dotted.split("."):
        nxt = []
        for p in paths:
            if part == WILDCARD:
                cur = _lookup(dumped, p[:-1]) if p else dumped
                if not isinstance(cur, list) or not cur:
                    raise ConfigError(f"{source}: grid {dotted}{SHIFT}: {p[:-1] or 'the config'} is not a non-empty list")
                nxt += [f"{p}{i}." for i in range(len(cur))]
            else:
                nxt.append(f"{p}{part}.")
        paths = nxt
    out = [p[:-1] for p in paths]
    for p in out:
        try:
            value = _lookup(dumped, p)
        except (KeyError, IndexError, ValueError, TypeError):
            raise ConfigError(f"{source}: grid {dotted}{SHIFT}: no field {p}") from None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{source}: grid {dotted}{SHIFT}: {p} = {value!r} is not a number to shift")
    return out


def _grid_overrides(key: str, value: Any, base: dict, source: str) -> list[str]:
    """The ``--set`` strings of one grid value: the key itself, or for a shift key base + value at each of its paths."""
    if not key.endswith(SHIFT):
        return [_override(key, value)]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{source}: grid {key}: {value!r} is not a number (a shift key adds it)")
    return [_override(p, _lookup(base, p) + value) for p in _shift_paths(base, key[:-1], source)]


def expand_grid(config_path: str | Path, grid: dict[str, list[Any]], fixed: list[str] | None = None,
                seeds: int = 1, candidates: dict[str, dict[str, Any]] | None = None) -> list[Cell]:
    """Every cell of the cartesian product of ``grid`` on top of ``config_path`` + ``fixed``.

    A key ending in ``+`` (``SHIFT``) is a shift: its value is added to the base config's number at that
    path, or at every element of a list given as ``*`` (``scenario.pushes.*.start+: [0, 0.02]`` moves
    the whole push schedule by 0 and 20 ms); the cell's parameter is the shift itself.

    ``fixed`` are ``--set`` strings applied to every cell. ``seeds`` > 1 adds a grid axis
    ``seed`` = 0 .. seeds-1 written to the config's seed field; a config without one is
    deterministic and ``seeds`` > 1 is refused. The key ``candidate`` (``CANDIDATE_KEY``) takes names of
    ``candidates``, each a set of dotted overrides applied together; the cell's parameter is the name. Raises
    ConfigError before anything runs when a key or value is invalid, or when two cells resolve to the same config.
    """
    source = str(config_path)
    fixed = list(fixed or [])
    base = load_config(config_path, fixed)
    if not grid and seeds <= 1:
        raise ConfigError(f"{source}: the grid is empty (give at least one --grid key=v1,v2,...)")
    for key, values in grid.items():
        if not values:
            raise ConfigError(f"{source}: --grid {key}: no values")
    axes = dict(grid)
    seed_field = None
    if seeds > 1:
        seed_field = seed_path(base)
        if seed_field is None:
            raise ConfigError(f"{source}: --seeds {seeds}: config {base.name!r} has no seed field "
                              f"(scenario {base.scenario.type!r} is deterministic); use --seeds 1")
        if SEED_KEY in axes or seed_field in axes:
            raise ConfigError(f"{source}: --seeds {seeds}: the grid already sweeps the seed")
        axes[SEED_KEY] = list(range(seeds))
    keys = list(axes)
    base_dumped = base.model_dump(mode="json")
    cells: dict[str, Cell] = {}
    for combo in itertools.product(*(axes[k] for k in keys)):
        overrides = []
        for key, value in zip(keys, combo):
            if key == SEED_KEY:
                overrides.append(_override(seed_field or key, value))
            elif key == CANDIDATE_KEY:
                if value not in (candidates or {}):
                    raise ConfigError(f"{source}: --grid {key}: {value!r} is not one of the study's candidates")
                overrides += [_override(k, v) for k, v in candidates[value].items()]
            else:
                overrides += _grid_overrides(key, value, base_dumped, source)
        try:
            cfg = load_config(config_path, fixed + overrides)
        except ConfigError as exc:
            raise ConfigError(f"{exc} (grid cell {dict(zip(keys, combo))})") from None
        dumped = cfg.model_dump(mode="json")
        params = {k: (v if k.endswith(SHIFT) or k == CANDIDATE_KEY
                      else _lookup(dumped, (seed_field or k) if k == SEED_KEY else k))
                  for k, v in zip(keys, combo)}
        sha = config_hash(cfg)
        if sha in cells:
            raise ConfigError(f"{source}: grid cells {cells[sha].params} and {params} resolve to the same config")
        cells[sha] = Cell(params, cfg, sha)
    return list(cells.values())


def study_cells(study: Study) -> list[Cell]:
    """The cells of a study file (its base config, fixed overrides, grid and seeds)."""
    fixed = [_override(k, v) for k, v in study.set.items()]
    return expand_grid(study.base_path(), study.grid, fixed, study.seeds, study.candidates)


@dataclass
class Plan:
    """A sweep ready to run: its cells, what to record in DIR/sweep.json, the study if any."""

    cells: list[Cell]
    spec: dict
    study: Study | None

    @property
    def keys(self) -> list[str]:
        return list(self.cells[0].params) if self.cells else []


def _display(path: Path) -> str:
    path = Path(path).resolve()
    return str(path.relative_to(REPO_ROOT)) if path.is_relative_to(REPO_ROOT) else str(path)


def plan_sweep(path: str | Path, grid_options: list[str] | None = None, set_options: list[str] | None = None,
               seeds: int | None = None) -> Plan:
    """Cells of ``repro sweep PATH``: a run config with ``--grid`` axes, or a study file.

    For a study, ``--grid`` replaces or adds axes, ``--set`` adds fixed overrides and
    ``seeds`` (when given) replaces the study's. Raises ConfigError before anything runs.
    """
    source = str(path)
    grid = parse_grid(grid_options or [], source)
    fixed = list(set_options or [])
    study = None
    candidates = None
    if is_study_file(path):
        study = load_study(path)
        base = study.base_path()
        grid = {**study.grid, **grid}
        fixed = [_override(k, v) for k, v in study.set.items()] + fixed
        seeds = study.seeds if seeds is None else seeds
        candidates = study.candidates
    else:
        base = Path(path)
    cells = expand_grid(base, grid, fixed, seeds or 1, candidates)
    spec = {"base": _display(base), "grid": grid, "set": fixed, "seeds": seeds or 1, "cells": len(cells),
            "candidates": candidates or {},
            "controller": None if study is None else study.controller,
            "study": None if study is None else {"name": study.name, "file": _display(Path(path)),
                                                 "x": study.x, "y": study.y, "metric": study.metric,
                                                 "labels": study.labels, "mark": study.mark,
                                                 "figure": _display(study.figure_path())}}
    return Plan(cells, spec, study)
