"""`repro reproduce-all`: run every figure config (in parallel, cached), make the figures, write REPORT.md.

Stages, each a function: ``discover_configs`` (the registry: every ``configs/*.yaml``), ``plan``
(which runs are cached), ``execute`` (the others, in a process pool over the machine's cores,
each a ``repro.run.run_config`` into ``runs/<name>/``), ``make_figures`` (through
``repro.scenarios.figures()``), ``make_movies`` (``figures/movies/<name>.gif`` per paper-figure config,
``repro.plots.movie``), and ``repro.report.write_report``.

Figures and movies are made again only when what they are drawn from changed (``RenderCache``): the
SHA-256 of the config's traces (its own and its variants' ``trace.csv``, and ``meta.json`` without the
wall times and the commit), every repro source file, and the installed versions; ``rendered.json``
in ``figures/`` and ``figures/movies/`` holds that key and each file's SHA-256, so a figure edited or
deleted by hand is drawn again. The same trace draws the same bytes (the committed figures come out
unchanged), so on a fresh clone whose runs reproduce the committed traces nothing is drawn.

Cache: a run folder is reused when its ``cache.json`` (beside ``meta.json``) holds the same key,
the SHA-256 of four parts: the resolved config; the repro source files the run imported (their
names and contents, recorded by the worker that ran it; the post-processing in
``POSTPROCESSING`` is left out); the model file; the versions of Python and of every installed
distribution. Recording what the run imported keeps the cache valid while unrelated modules
(plots, studies, symbolic checks) change, and a change to any imported file, or a new import
from one, changes the key. Runs are deterministic (tests/test_squat.py), so the same key means
the same trace.
"""
from __future__ import annotations

import hashlib
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Callable

from repro.config import Config, load_config
from repro.errors import ConfigError
from repro.rendered import RenderCache, dependency_versions, file_sha, sources_digest
from repro.rendered import digest as _digest

REPO_ROOT = Path(__file__).resolve().parent.parent
PACKAGE = REPO_ROOT / "repro"
CONFIG_DIR = REPO_ROOT / "configs"
RUNS_DIR = REPO_ROOT / "runs"
FIGURES_DIR = REPO_ROOT / "figures"
REPORT_PATH = REPO_ROOT / "REPORT.md"
CACHE_FILE = "cache.json"
# Files (relative to repro/) that only read traces or drive runs; they cannot change a trace.
POSTPROCESSING = ("plots/", "metrics.py", "report.py", "reproduce.py", "rendered.py", "regress.py", "cli.py")


# --- what to run -----------------------------------------------------------------------------------
def discover_configs(config_dir: Path = CONFIG_DIR) -> dict[str, Path]:
    """Every figure config: ``configs/<name>.yaml`` by name, sorted (the name is the file's stem)."""
    paths = sorted(Path(config_dir).glob("*.yaml"))
    if not paths:
        raise ConfigError(f"{config_dir}: no *.yaml configs found")
    return {p.stem: p for p in paths}


def simulation_sources(package: Path = PACKAGE) -> list[Path]:
    """The repro source files a trace depends on (sorted), i.e. all but ``POSTPROCESSING``."""
    out = []
    for p in sorted(package.rglob("*.py")):
        rel = p.relative_to(package).as_posix()
        if not any(rel == x or (x.endswith("/") and rel.startswith(x)) for x in POSTPROCESSING):
            out.append(p)
    return out


def model_file(cfg: Config) -> Path:
    from repro.model.robot import MODELS

    p = MODELS.get(cfg.model, Path(cfg.model))
    return p if p.is_absolute() else REPO_ROOT / p


def source_hashes(files, package: Path = PACKAGE) -> dict[str, str]:
    """``{path relative to repro/: SHA-256 of its content}`` ("missing" for a file that is gone)."""
    out = {}
    for rel in sorted(files):
        p = Path(package) / rel
        out[rel] = hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else "missing"
    return out


def model_hash(cfg: Config) -> str:
    model = model_file(cfg)
    return hashlib.sha256(model.read_bytes()).hexdigest() if model.is_file() else f"missing:{model}"


def cache_key(cfg: Config, sources: dict[str, str], deps: dict[str, str] | None = None,
              model_sha: str | None = None) -> tuple[str, dict]:
    """The run cache key (hex SHA-256) and its parts, each a SHA-256, for diagnosing a cache miss.

    ``sources``: ``source_hashes`` of the files the run imported; ``model_sha``: the model file's
    SHA-256 (default: read it now).
    """
    parts = {
        "config": _digest(cfg.model_dump(mode="json")),
        "sources": _digest(sources),
        "model": model_sha if model_sha is not None else model_hash(cfg),
        "dependencies": _digest(deps if deps is not None else dependency_versions()),
    }
    return _digest(parts), parts


@dataclass
class Job:
    name: str
    config_path: Path
    run_dir: Path
    duration: float  # s simulated
    cfg: Config
    key: str | None  # None: no previous run to compare with
    parts: dict | None
    cached: bool = False
    status: str | None = None  # ok | fell | diverged | error
    t_end: float | None = None  # s
    wall_s: float | None = None
    error: str | None = None
    sources: dict | None = None  # files the run imported and their hashes
    overrides: list[str] = field(default_factory=list)  # this job's own --set (a variant's), after the global ones
    parent: str | None = None  # a variant: the config whose claims need it (repro.metrics.variant_runs)


def _read_cache(run_dir: Path) -> dict:
    p = run_dir / CACHE_FILE
    try:
        return json.loads(p.read_text())
    except (OSError, ValueError):
        return {}


def plan(configs: dict[str, Path], runs_dir: Path = RUNS_DIR, force: bool = False, overrides: list[str] | None = None) -> list[Job]:
    """One Job per config; ``cached`` when its run folder holds a trace made with the same key."""
    from repro.assess import variant_runs

    deps = dependency_versions()
    jobs = []

    def add(name, path, own: list[str], parent: str | None):
        cfg = load_config(path, list(overrides or []) + own)
        run_dir = Path(runs_dir) / name
        cache = _read_cache(run_dir)
        key = parts = None
        if isinstance(cache.get("sources"), dict):
            key, parts = cache_key(cfg, source_hashes(cache["sources"]), deps)
        cached = (not force and key is not None and cache.get("key") == key
                  and (run_dir / "trace.csv").is_file() and (run_dir / "meta.json").is_file())
        job = Job(name, path, run_dir, cfg.duration, cfg, key, parts, cached, overrides=list(own), parent=parent)
        if cached:
            job.status = cache.get("status")
        jobs.append(job)
        return cfg

    for name, path in configs.items():
        cfg = add(name, path, [], None)
        for suffix, own in variant_runs(cfg.model_dump(mode="json")).items():  # the runs its claims need
            add(f"{name}+{suffix}", path, own, name)
    return jobs


def why_not_cached(job: Job) -> str:
    """Which parts of the key changed since the folder's last run ("no previous run" when none)."""
    cache = _read_cache(job.run_dir)
    old = cache.get("parts")
    if not old or job.parts is None:
        return "no previous run"
    changed = [k for k in job.parts if old.get(k) != job.parts[k]]
    if "sources" in changed:
        recorded = cache.get("sources") or {}
        files = [f for f, h in source_hashes(recorded).items() if recorded.get(f) != h]
        changed[changed.index("sources")] = "sources " + ", ".join(files[:4]) + (" ..." if len(files) > 4 else "")
    return "changed: " + "; ".join(changed) if changed else "forced"


# --- running ---------------------------------------------------------------------------------------
def imported_sources(package: Path = PACKAGE) -> list[str]:
    """The simulation source files (relative to repro/) this process has imported so far."""
    allowed = {p.relative_to(package).as_posix() for p in simulation_sources(package)}
    names = {rel.rsplit("/", 1)[-1] for rel in allowed}
    root = Path(package).resolve()
    out = set()
    for mod in list(sys.modules.values()):
        f = getattr(mod, "__file__", None)
        # resolve only the files named like a source (resolving all ~2000 modules' paths took 0.3-0.4 s a run)
        if f and os.path.basename(f) in names and Path(f).resolve().is_relative_to(root):
            rel = Path(f).resolve().relative_to(root).as_posix()
            if rel in allowed:
                out.add(rel)
    return sorted(out)


def _run_one(config_path: str, run_dir: str, overrides: list[str]) -> tuple[str, float, float, dict, str, dict]:
    """Worker: one run_config in a fresh process.

    Returns (status, t_end s, wall s, cache key, its parts, imported sources' hashes). The
    sources and the model are hashed before the run reads them, so a file edited during the run
    records its old content and the next plan sees a changed key (a rerun, never a stale hit).
    """
    before = source_hashes([p.relative_to(PACKAGE).as_posix() for p in simulation_sources()])
    cfg = load_config(config_path, overrides)
    model_sha = model_hash(cfg)
    from repro.run import run_config

    res = run_config(cfg, Path(run_dir))
    used = {rel: before.get(rel, "missing") for rel in imported_sources()}
    key, parts = cache_key(cfg, used, model_sha=model_sha)
    return res.status, float(res.t_end), float(res.meta["wall_time_s"]), key, parts, used


def _write_cache(job: Job) -> None:
    from repro.traces import write_meta  # atomic, sorted JSON

    write_meta(job.run_dir / CACHE_FILE, {"key": job.key, "parts": job.parts, "sources": job.sources, "status": job.status,
                                          "config": job.config_path.name})


def execute(jobs: list[Job], workers: int | None = None, overrides: list[str] | None = None,
            log: Callable[[str], None] = print) -> None:
    """Run the jobs that are not cached, longest first, in up to ``workers`` processes (default: cores)."""
    todo = sorted((j for j in jobs if not j.cached), key=lambda j: -j.duration)
    if not todo:
        return
    workers = max(1, min(workers or os.cpu_count() or 1, len(todo)))
    log(f"running {len(todo)} config(s) on {workers} process(es): {', '.join(j.name for j in todo)}")
    for j in todo:
        (j.run_dir / CACHE_FILE).unlink(missing_ok=True)  # a run interrupted from here on leaves no valid key
    t0 = time.perf_counter()
    # spawned workers, each running jobs one after another: a process's imports cost 1.5 s, and every run imports the
    # same simulation sources (the scenario registry imports every scenario), so a run's recorded sources are the
    # same in a reused process as in a fresh one; runs are deterministic across and within processes (cmp of all
    # of reproduce-all's traces, docs/performance.md)
    # each worker first compiles its share of the kernels (repro.precompile): with an empty cache the workers
    # used to compile the same tree each
    ctx = get_context("spawn")
    from repro.precompile import end_session, init_worker

    session = f"{os.getpid()}-{time.time_ns()}"
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=init_worker,
                             initargs=(ctx.Value("i", 0), workers, session)) as pool:
        futures = {pool.submit(_run_one, str(j.config_path), str(j.run_dir), list(overrides or []) + j.overrides): j
                   for j in todo}
        for n, fut in enumerate(as_completed(futures), 1):
            j = futures[fut]
            try:
                j.status, j.t_end, j.wall_s, j.key, j.parts, j.sources = fut.result()
            except Exception as exc:  # a crashed run is reported, the others go on
                j.status, j.error = "error", f"{type(exc).__name__}: {exc}"
                log(f"[{n}/{len(todo)}] {j.name}: FAILED: {j.error}")
                continue
            _write_cache(j)
            log(f"[{n}/{len(todo)}] {j.name}: {j.status} at t = {j.t_end:g} s of {j.duration:g} s, wall {j.wall_s:.1f} s "
                f"(elapsed {time.perf_counter() - t0:.0f} s) -> {_shown(j.run_dir)}")
    end_session(session)


def _shown(p: Path) -> str:
    p = Path(p).resolve()
    return str(p.relative_to(REPO_ROOT)) if p.is_relative_to(REPO_ROOT) else str(p)


# --- figures ---------------------------------------------------------------------------------------
VOLATILE_META = ("wall_time_s", "timing_s", "git_commit", "source_sha256")  # meta.json entries no figure draws (the
# sources are in the render key themselves)


def render_key(job: Job, jobs: list[Job], package: Path = PACKAGE) -> str | None:
    """What ``job``'s figures and movie are drawn from, as one SHA-256; None when a run file is missing.

    Its traces (its own run and its variants', ``trace.csv`` and ``meta.json`` less ``VOLATILE_META``), every
    repro source file, and the versions of Python and the installed distributions.
    """
    runs = {}
    for j in [job] + [v for v in jobs if v.parent == job.name]:
        try:
            meta = json.loads((j.run_dir / "meta.json").read_text())
            runs[j.name] = {"trace": file_sha(j.run_dir / "trace.csv"),
                            "meta": _digest({k: v for k, v in meta.items() if k not in VOLATILE_META})}
        except (OSError, ValueError):
            return None
    return _digest({"runs": runs, "sources": sources_digest(package), "dependencies": dependency_versions()})


def make_figures(jobs: list[Job], figures_dir: Path = FIGURES_DIR, log: Callable[[str], None] = print,
                 force: bool = False) -> tuple[dict[str, list[Path]], list[str]]:
    """Each run's figures through repro.scenarios.figures(), unless ``RenderCache`` has them; returns (figures by name, errors)."""
    figures: dict[str, list[Path]] = {j.name: [] for j in jobs}
    errors: list[str] = []
    cache = RenderCache(figures_dir, force)
    try:
        from repro.scenarios import figures as registered_figures

        FIGURES = registered_figures()
    except Exception as exc:
        msg = f"the figures failed to import ({type(exc).__name__}: {exc}): no figures made"
        log(msg)
        return figures, [msg]
    for j in jobs:
        if j.status == "error" or not (j.run_dir / "trace.csv").is_file():
            continue
        if j.parent is not None:  # a variant run: its numbers go into its parent's claims
            continue
        if j.name not in FIGURES:
            log(f"{j.name}: no figure in its scenario's registry entry: figure skipped")
            continue
        key = render_key(j, jobs)
        reused = cache.reuse(j.name, key)
        if reused is not None:
            figures[j.name] = reused
            log(f"{j.name}: figures up to date ({', '.join(_shown(p) for p in reused)})")
            continue
        try:
            figures[j.name] = [Path(p) for p in FIGURES[j.name](j.run_dir, Path(figures_dir))]
        except Exception as exc:
            msg = f"{j.name}: figure failed: {type(exc).__name__}: {exc}"
            log(msg)
            errors.append(msg)
            continue
        cache.record(j.name, key, figures[j.name])
        for p in figures[j.name]:
            log(f"wrote {_shown(p)}")
    cache.save()
    return figures, errors


def make_movies(jobs: list[Job], movies_dir: Path, log: Callable[[str], None] = print,
                force: bool = False) -> tuple[dict[str, Path], list[str]]:
    """``movies_dir/<name>.gif`` (repro.plots.movie) for each paper-figure config (those in repro.scenarios.figures()) that has a
    trace, unless ``RenderCache`` has it."""
    movies: dict[str, Path] = {}
    errors: list[str] = []
    cache = RenderCache(movies_dir, force)
    try:
        from repro.scenarios import figures as registered_figures

        FIGURES = registered_figures()
        from repro.plots.movie import MAX_BYTES, animate, movie_summary, progress_lines
    except Exception as exc:
        msg = f"repro.plots.movie failed to import ({type(exc).__name__}: {exc}): no movies made"
        log(msg)
        return movies, [msg]
    for j in jobs:
        if j.name not in FIGURES or j.status == "error" or not (j.run_dir / "trace.csv").is_file():
            continue
        key = render_key(j, jobs)
        reused = cache.reuse(j.name, key)
        if reused is not None:
            path = movies[j.name] = reused[0]
            log(f"{j.name}: movie up to date ({_shown(path)})")
        else:
            try:
                movie = animate(j.run_dir, Path(movies_dir) / f"{j.name}.gif", progress=progress_lines(log, f"movie {j.name}"))
            except Exception as exc:
                msg = f"{j.name}: movie failed: {type(exc).__name__}: {exc}"
                log(msg)
                errors.append(msg)
                continue
            path = movies[j.name] = movie.path
            cache.record(j.name, key, [movie.path])
            log(movie_summary(movie).replace(str(movie.path), _shown(movie.path)))
        size = path.stat().st_size
        if size > MAX_BYTES:
            msg = f"{_shown(path)}: {size / 2 ** 20:.2f} MiB, over the {MAX_BYTES / 2 ** 20:g} MiB a movie may take"
            log(msg)
            errors.append(msg)
    cache.save()
    return movies, errors


# --- the whole thing -------------------------------------------------------------------------------
@dataclass
class Summary:
    jobs: list[Job]
    figures: dict[str, list[Path]]
    report: Path | None
    errors: list[str] = field(default_factory=list)
    entries: list | None = None  # repro.report.collect's, which the report was rendered from

    @property
    def ok(self) -> bool:
        return not self.errors


def reproduce_all(config_dir: Path = CONFIG_DIR, runs_dir: Path = RUNS_DIR, figures_dir: Path = FIGURES_DIR,
                  report_path: Path = REPORT_PATH, reference_dir: Path | None = None, force: bool = False,
                  workers: int | None = None, run: bool = True, overrides: list[str] | None = None,
                  log: Callable[[str], None] = print) -> Summary:
    """Run (or reuse) every config, regenerate its figures and write the report.

    ``run=False`` (``repro report``) never simulates: configs without a run folder are reported as
    not run. ``overrides`` (``--set``) apply to every config and are part of the cache key.
    """
    from repro.report import collect, write_report

    t0 = time.perf_counter()
    configs = discover_configs(config_dir)
    jobs = plan(configs, runs_dir, force, overrides)
    for j in jobs:
        if j.cached:
            log(f"{j.name}: reusing {_shown(j.run_dir)} (cache key {j.key[:12]}, status {j.status})")
        elif run:
            log(f"{j.name}: to run, {j.duration:g} s ({why_not_cached(j)})")
        elif (j.run_dir / "trace.csv").is_file():
            j.status = _read_status(j.run_dir)
            log(f"{j.name}: using {_shown(j.run_dir)}, which is out of date ({why_not_cached(j)})")
        else:
            j.status = "error"
            j.error = f"no run in {_shown(j.run_dir)}: run `repro reproduce-all`"
            log(f"{j.name}: {j.error}")
    if run:
        execute(jobs, workers, overrides, log)
    figures, errors = make_figures(jobs, figures_dir, log, force)
    movies, movie_errors = make_movies(jobs, Path(figures_dir) / "movies", log, force)
    for name, path in movies.items():
        figures[name].append(path)  # the report shows it after the figures
    errors += movie_errors
    errors = [f"{j.name}: {j.error}" for j in jobs if j.error] + errors
    entries = collect(jobs, figures, reference_dir)  # measured once, for the report and README's block
    report = write_report(jobs, figures, report_path, reference_dir, entries=entries)
    log(f"wrote {_shown(report)} ({len(jobs)} config(s), {time.perf_counter() - t0:.1f} s)")
    return Summary(jobs, figures, report, errors, entries)


def _read_status(run_dir: Path) -> str | None:
    try:
        return json.loads((run_dir / "meta.json").read_text()).get("status")
    except (OSError, ValueError):
        return None
