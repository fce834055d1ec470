"""The ``repro`` command line: a thin typer layer over library functions.

Exit codes (shared/CONTRACT.md): 0 ok, 1 fell / diverged / controller error / a check failed, 2 bad input,
130 interrupted (SIGINT, SIGTERM).
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path
from typing import List, Optional

import typer
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

from repro.errors import ConfigError, ModelError, ReproError

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="Reproduce Hyon & Cheng (2006) on DART: run configs, plot the paper's figures.")
console = Console(stderr=True)
REPO_ROOT = Path(__file__).resolve().parent.parent
CONFIG_DIR = REPO_ROOT / "configs"


def _fail(msg: str, code: int = 2) -> None:
    """One line on stderr, then exit (2: bad input)."""
    typer.echo(f"error: {msg}", err=True)
    raise typer.Exit(code)


def _interrupted(msg: str) -> None:
    """One line on stderr, then exit 130 (shared/CONTRACT.md: interrupted)."""
    typer.echo(msg, err=True)
    raise typer.Exit(130)


def say(msg: str) -> None:
    """A progress line on stderr, never wrapped."""
    console.print(msg, markup=False, highlight=False, soft_wrap=True)


class PlainProgress:
    """Progress for a log or a pipe: a plain line on stderr about every ``fraction`` of the run or ``period`` s of wall time."""

    def __init__(self, name: str, emit=None, clock=time.monotonic, fraction: float = 0.1, period: float = 10.0):
        self.name, self.emit, self.clock = name, emit or say, clock
        self.fraction, self.period = fraction, period
        self.start = self.last = clock()
        self.next = fraction

    def __call__(self, t: float, total: float) -> None:
        now = self.clock()
        done = t / total if total > 0 else 1.0
        if done + 1e-9 < self.next and now - self.last < self.period:
            return
        self.emit(f"{self.name}: {t:.2f} / {total:.2f} s simulated ({done:.0%}), wall {now - self.start:.1f} s")
        self.last = now
        self.next = (math.floor(done / self.fraction + 1e-9) + 1) * self.fraction


def _progress_run(cfg, out: Path, controller: str | None = None):
    """run_config with a progress bar on a terminal, plain lines (PlainProgress) elsewhere."""
    from repro.run import run_config

    if not console.is_terminal:
        return run_config(cfg, out, progress=PlainProgress(cfg.name), controller=controller)
    with Progress(TextColumn("[bold]{task.description}"), BarColumn(), TextColumn("{task.fields[t]:.2f} / {task.total:.2f} s sim"),
                  TimeRemainingColumn(), console=console, transient=True) as bar:
        task = bar.add_task(cfg.name, total=cfg.duration, t=0.0)
        return run_config(cfg, out, progress=lambda t, T: bar.update(task, completed=t, t=t), controller=controller)


@app.command()
def run(config: Path = typer.Argument(..., help="a YAML config, e.g. configs/squat.yaml"),
        out_text: str = typer.Option(..., "--out", metavar="DIR", help="output folder for trace.csv and meta.json"),
        set_: Optional[List[str]] = typer.Option(None, "--set", help="override, e.g. --set duration=2"),
        controller: Optional[str] = typer.Option(None, "--controller", metavar="MODULE:NAME",
                                                 help="another controller's factory, e.g. repro.control.custom:JointPD (default: the paper's)"),
        force: bool = typer.Option(False, "--force", help="replace an earlier run in OUT (once the new files are complete)")):
    """Run one simulation; writes OUT/trace.csv and OUT/meta.json."""
    from repro.config import load_config
    from repro.control.custom import make_controller
    from repro.model.robot import load_robot
    from repro.interrupt import EXIT_INTERRUPTED, raise_on_sigterm
    from repro.traces import check_out_dir

    raise_on_sigterm()  # outside the run's loop SIGTERM, as Ctrl-C, ends the command with one line
    try:
        cfg = load_config(config, set_ or [])
        out = check_out_dir(out_text, force)  # before the run: a run is never lost to a bad --out
        robot = load_robot(cfg.model)  # a broken model is bad input: fail before writing anything
        if controller is not None:
            make_controller(robot, cfg, controller)  # likewise a controller that cannot be made
    except (ConfigError, ModelError) as exc:
        _fail(str(exc))
    except KeyboardInterrupt:
        _interrupted(f"interrupted: {config}: before the run began; nothing written")
    say(f"read {config}; running {cfg.name} for {cfg.duration:g} s" + (f" with {controller}" if controller else ""))
    try:
        res = _progress_run(cfg, out, controller)
    except ReproError as exc:
        _fail(str(exc))
    except OSError as exc:  # the folder went away or filled up during the run
        _fail(f"--out {out}: could not write the run: {exc.strerror or exc}", 1)
    except KeyboardInterrupt:  # a signal outside the loop's control ticks (building the world, writing)
        _interrupted(f"interrupted: {config}: outside the control loop; {out} left as it was")
    wall = res.meta["wall_time_s"]
    say(f"wrote {out / 'trace.csv'} and {out / 'meta.json'}: status {res.status}, t_end {res.t_end:.3f} s, "
                  f"wall {wall:.1f} s" + (f" ({res.fall_reason})" if res.fall_reason else ""))
    raise typer.Exit({"ok": 0, "interrupted": EXIT_INTERRUPTED}.get(res.status, 1))


@app.command("list")
def list_configs():
    """Name every shipped config: the paper figures, then the project's experiments, each with its commands."""
    from repro.config import load_config
    from repro.assess import is_paper_figure
    from repro.scenarios import figures as registered_figures

    FIGURES = registered_figures()

    groups: dict[bool, list[tuple[str, str]]] = {True: [], False: []}
    for path in sorted(CONFIG_DIR.glob("*.yaml")):
        try:
            cfg = load_config(path)
        except ConfigError as exc:
            _fail(str(exc))
        groups[is_paper_figure(cfg.model_dump(mode="json"))].append((path.stem, cfg.description))
    for paper, title in ((True, "paper figures"), (False, "project experiments (no paper figure)")):
        if not groups[paper]:
            continue
        typer.echo(f"{title}:")
        for name, description in groups[paper]:
            typer.echo(f"  {name:18s} {description}")
            run = f"repro run configs/{name}.yaml --out DIR"
            if name in FIGURES:
                typer.echo(f"  {'':18s} {run}; repro plot {name} --run DIR; repro check DIR")
            else:
                typer.echo(f"  {'':18s} {run}; repro check DIR (no plot: not a paper figure)")
    typer.echo("configs/studies/*.yaml: parameter studies, `repro sweep configs/studies/NAME.yaml` (docs/sweeps.md)")


@app.command()
def plot(name: str = typer.Argument(..., help="config name, e.g. squat"),
         run_dir: Optional[Path] = typer.Option(None, "--run", help="the run folder to plot (repro run configs/NAME.yaml --out DIR makes one)"),
         out_dir: Optional[Path] = typer.Option(None, "--out", help="where the figures go (default: RUN/figures)")):
    """Draw a paper figure from a run's trace, into RUN/figures (the shipped figures/ are `make reproduce-all`'s)."""
    from repro.scenarios import figures as registered_figures

    FIGURES = registered_figures()
    if name not in FIGURES:
        if (CONFIG_DIR / f"{name}.yaml").is_file():
            _fail(f"plot {name!r}: configs/{name}.yaml is a project experiment with no paper figure to draw; "
                  f"`repro check DIR` gives its numbers (figures: {', '.join(sorted(FIGURES))})")
        _fail(f"plot {name!r}: unknown figure (known: {', '.join(sorted(FIGURES))})")
    if run_dir is None:
        _fail(f"plot {name}: --run DIR is required: the run to plot (make one with `repro run configs/{name}.yaml --out DIR`)")
    if not (run_dir / "trace.csv").is_file():
        _fail(f"{run_dir / 'trace.csv'}: trace not found")
    out_dir = out_dir if out_dir is not None else run_dir / "figures"
    try:
        written_paths = FIGURES[name](run_dir, out_dir)
    except (ReproError, FileNotFoundError, ValueError) as exc:  # a trace that does not fit the figure
        _fail(f"plot {name}: {exc}")
    for written in written_paths:
        say(f"wrote {written}")


@app.command()
def check(run_dir: Path = typer.Argument(..., metavar="RUN", help="a run folder (trace.csv, meta.json) of a shipped config, any overrides"),
          json_out: Optional[Path] = typer.Option(None, "--json", metavar="FILE", help="also write the table as JSON")):
    """The paper figure's claims for a run, the sanity checks apart, and the verdict; exit 0 when every claim holds, 1 otherwise."""
    from repro.check import check_run, render, write_json

    try:
        res = check_run(run_dir)
    except (ReproError, ValueError) as exc:
        _fail(str(exc))
    if json_out is not None:
        try:
            write_json(res, json_out)
        except OSError as exc:
            _fail(f"--json {json_out}: could not write: {exc.strerror or exc}")
    cfg_name = (res.meta or {}).get("config", {}).get("name", res.assessment.scenario)
    typer.echo(render(res, f"configs/{cfg_name}.yaml"))
    if json_out is not None:
        say(f"wrote {json_out}")
    raise typer.Exit(0 if res.passed else 1)


@app.command()
def animate(name: str = typer.Argument(..., help="config name of the run, e.g. squat (for the defaults and a check of meta.json)"),
            run_dir: Optional[Path] = typer.Option(None, "--run", help="the run folder to animate"),
            out: Optional[Path] = typer.Option(None, "--out", help="the GIF to write (default: RUN/NAME.gif)"),
            fps: int = typer.Option(25, "--fps", help="frames per second of simulated time (must divide 100)")):
    """Write a real-time GIF movie of a run from its trace: side, front and top views (docs/movies.md)."""
    from repro.plots.movie import animate as make_movie, movie_summary, progress_lines

    if run_dir is None:
        _fail(f"animate {name}: --run DIR is required: the run to animate (make one with `repro run configs/{name}.yaml --out DIR`)")
    out = out or run_dir / f"{name}.gif"  # the shipped figures/movies/ are `make reproduce-all`'s
    with Progress(TextColumn(f"[bold]animate {name}"), BarColumn(), TextColumn("{task.completed}/{task.total} frames"),
                  TimeRemainingColumn(), console=console, transient=True, disable=not console.is_terminal) as bar:
        task = bar.add_task(name, total=None)
        plain = progress_lines(say, f"animate {name}")

        def progress(done: int, total: int) -> None:
            bar.update(task, completed=done, total=total)
            if not console.is_terminal:
                plain(done, total)

        try:
            movie = make_movie(run_dir, out, fps=fps, progress=progress, name=name)
        except ReproError as exc:
            _fail(str(exc))
    say(movie_summary(movie))


@app.command()
def sweep(config: Path = typer.Argument(..., help="a run config (configs/squat.yaml) or a study (configs/studies/NAME.yaml)"),
          grid: Optional[List[str]] = typer.Option(None, "--grid", help="a grid axis, key.path=v1,v2,... (repeatable)"),
          set_: Optional[List[str]] = typer.Option(None, "--set", help="a fixed override for every cell, e.g. --set duration=6"),
          seeds: Optional[int] = typer.Option(None, "--seeds", min=1, help="seeds per cell (only for configs with a seed field)"),
          out: Optional[Path] = typer.Option(None, "--out", help="output folder (default for a study: runs/studies/NAME)"),
          workers: Optional[int] = typer.Option(None, "--workers", min=1, help="local Dask worker processes (default: cores)"),
          scheduler: Optional[str] = typer.Option(None, "--scheduler", help="a Dask scheduler, tcp://HOST:PORT (default: a local cluster)"),
          force: bool = typer.Option(False, "--force", help="rerun finished cells too"),
          controller: Optional[str] = typer.Option(None, "--controller", metavar="MODULE:NAME",
                                                   help="run another controller in every cell (needs --out; default: the paper's)")):
    """Run every cell of a parameter grid with Dask; writes OUT/results.csv, .parquet and OUT/cells/."""
    from repro.control.custom import load_factory
    from repro.studies import plan_sweep
    from repro.sweep import run_sweep
    from repro.interrupt import raise_on_sigterm
    from repro.traces import check_out_dir

    raise_on_sigterm()
    try:
        plan = plan_sweep(config, grid or [], set_ or [], seeds)
        if controller is not None:
            load_factory(controller)
            if out is None:
                raise ConfigError(f"--controller {controller}: --out DIR is required (the study's default folder "
                                  "holds the study's own controller)")
            plan.spec["controller"] = controller
        elif plan.study is not None and plan.study.controller is not None:
            controller = plan.study.controller  # the study names its controller
            load_factory(controller)
    except ConfigError as exc:
        _fail(str(exc))
    if out is None:
        if plan.study is None:
            _fail(f"{config}: --out DIR is required (only a study file has a default)")
        out = REPO_ROOT / "runs" / "studies" / plan.study.name
    try:
        check_out_dir(out, run_files=())  # a sweep resumes in its folder: only a file or an unwritable place is bad
    except ConfigError as exc:
        _fail(str(exc))
    where = f"on {scheduler}" if scheduler else f"on {workers or 'one per core'} local workers"
    say(f"read {config}; {len(plan.cells)} cell{'' if len(plan.cells) == 1 else 's'} over {', '.join(plan.keys)} into {out}, {where}")
    counts: dict = {}
    with Progress(TextColumn("[bold]sweep"), BarColumn(), TextColumn("{task.completed}/{task.total} cells"),
                  TextColumn("{task.fields[counts]}"), TimeRemainingColumn(), console=console, transient=True,
                  disable=not console.is_terminal) as bar:
        task = bar.add_task("sweep", total=len(plan.cells), counts="")

        def on_cell(cell, row, reused):
            key = "reused" if reused else row["status"]
            counts[key] = counts.get(key, 0) + 1
            bar.update(task, advance=1, counts=" ".join(f"{k} {v}" for k, v in sorted(counts.items())))
            if not console.is_terminal and not reused:
                say(f"cell {cell.id} {cell.params}: {row['status']}" + (f" ({row['error']})" if row.get("error") else ""))

        try:
            res = run_sweep(plan.cells, out, plan.spec, workers=workers, scheduler=scheduler, force=force, on_cell=on_cell,
                            controller=controller)
        except KeyboardInterrupt:  # SIGINT, or SIGTERM (raise_on_sigterm): the running cells are cancelled
            _interrupted(f"interrupted: finished cells are kept in {out / 'cells'} and {out / 'results.csv'} lists "
                         "the rest as pending; run the same command again to resume")
        except OSError as exc:  # the scheduler could not be reached
            _fail(f"--scheduler {scheduler}: {exc}" if scheduler else str(exc))
    summary = ", ".join(f"{v} {k}" for k, v in res.counts().items())
    say(f"wrote {res.written[0]} and {res.written[1]}: {summary}; {res.n_reused} reused, {res.n_run} run, "
        f"wall {res.wall_time_s:.1f} s")
    raise typer.Exit(0 if res.table["status"].isin(("ok", "fell", "diverged")).all() else 1)


@app.command("plot-sweep")
def plot_sweep(run_dir: Path = typer.Argument(..., help="a sweep's output folder (holds results.csv)"),
               x: Optional[str] = typer.Option(None, "--x", help="grid key on the x axis (default: the study's)"),
               y: Optional[str] = typer.Option(None, "--y", help="second grid key: a heat map instead of a line plot"),
               metric: Optional[str] = typer.Option(None, "--metric", help="results column to show, e.g. rms_com_err_z"),
               out: Optional[Path] = typer.Option(None, "--out", help="the PNG to write (default: DIR/METRIC.png)")):
    """Plot a sweep's metric against one grid key (line) or two (heat map), from results.csv only."""
    from repro.plots.sweep import plot_sweep as draw
    from repro.sweep import read_results, read_spec

    study = (read_spec(run_dir).get("study") or {}) if run_dir.is_dir() else {}
    if x is None:
        x, y = study.get("x"), y if y is not None else study.get("y")
    metric = metric or study.get("metric")
    if x is None or metric is None:
        _fail(f"{run_dir}: give --x and --metric (the folder is not a study's, so it has no defaults)")
    try:
        table = read_results(run_dir)
        written = draw(table, x, metric, out or run_dir / f"{metric}.png", y=y, source=str(run_dir / "results.csv"),
                       labels=study.get("labels"), mark=study.get("mark"))
    except (FileNotFoundError, ValueError, ReproError) as exc:
        _fail(str(exc))
    say(f"read {run_dir / 'results.csv'}; wrote {written}")


@app.command()
def tally(studies: List[str] = typer.Argument(..., metavar="STUDY...", help="study names (data/studies/NAME.csv) or sweep folders / results.csv files; a search's files together, e.g. lateral_step_speed_search lateral_step_push_search"),
          against: Optional[str] = typer.Option(None, "--against", metavar="NAME", help="also count each candidate cell by cell against candidate NAME, with the one-sided sign test")):
    """A search's tally: per candidate, the cells that pass the evaluation's rules, per study and in total (repro.tally)."""
    from repro.tally import lines, paired, paired_lines, read_study, schedule_of, tally as count
    from repro.evaluation import OFFSET_KEY

    try:
        tables = dict(read_study(s) for s in studies)
        schedules = {n: schedule_of(n) for n, d in tables.items() if OFFSET_KEY in d}
        table = count(tables, schedules)
        pairs = None if against is None else paired(tables, against, schedules)
    except (FileNotFoundError, ValueError, ReproError) as exc:
        _fail(str(exc))
    for line in lines(table):
        say(line)
    if pairs is not None:
        say("")
        for line in paired_lines(pairs, against):
            say(line)


@app.command()
def verify(json_out: Optional[Path] = typer.Option(None, "--json", help="also write the checks as JSON to this file"),
           configs: int = typer.Option(20, "--configs", min=1, help="random configurations per model"),
           seed: int = typer.Option(0, "--seed", help="seed of the random configurations")):
    """Symbolic checks (CasADi, DART, finite differences) of J_S, the GAF and the distribution; exit 1 if one fails."""
    from repro.symbolic.verify import run_verification, table, write_json

    try:
        results = run_verification(n_configs=configs, seed=seed)
    except ModelError as exc:
        _fail(str(exc))
    out = Console()
    if not out.is_terminal:
        out = Console(width=160)  # a file or pipe: keep the names and equations on one line
    out.print(table(results))
    failed = [c.name for c in results if not c.passed]
    if json_out is not None:
        write_json(results, json_out)
        console.print(f"wrote {json_out}", markup=False, highlight=False)
    console.print(f"{len(results) - len(failed)} of {len(results)} checks passed" + (f"; failed: {', '.join(failed)}" if failed else ""),
                  markup=False, highlight=False)
    raise typer.Exit(1 if failed else 0)


# options shared by reproduce-all, report (all of them) and regress (--reference-dir)
CONFIGS_OPT = typer.Option(CONFIG_DIR, "--configs", help="folder of the figure configs")
RUNS_OPT = typer.Option(REPO_ROOT / "runs", "--runs", help="folder of the run folders")
FIGURES_OPT = typer.Option(REPO_ROOT / "figures", "--figures", help="where the figures go")
REPORT_OPT = typer.Option(REPO_ROOT / "REPORT.md", "--report", help="the report to write")
REFERENCE_DIR_OPT = typer.Option(None, "--reference-dir", help="stored references (default data/reference)")
README_OPT = typer.Option(False, "--readme", help="also rewrite README.md's results block")


@app.command("reproduce-all")
def reproduce_all_cmd(force: bool = typer.Option(False, "--force", help="rerun every config, ignoring the cache"),
                      jobs: Optional[int] = typer.Option(None, "--jobs", min=1, help="parallel runs (default: one per core)"),
                      set_: Optional[List[str]] = typer.Option(None, "--set", help="override for every config (part of the cache key), e.g. --set duration=2"),
                      configs: Path = CONFIGS_OPT,
                      runs: Path = RUNS_OPT,
                      figures: Path = FIGURES_OPT,
                      report_path: Path = REPORT_OPT,
                      reference_dir: Optional[Path] = REFERENCE_DIR_OPT,
                      readme: bool = README_OPT):
    """Run every config in configs/ (in parallel, reusing cached runs), regenerate figures/ and REPORT.md."""
    from repro.reproduce import reproduce_all

    try:
        summary = reproduce_all(configs, runs, figures, report_path, reference_dir, force=force, workers=jobs,
                                overrides=set_ or [], log=say)
        if readme:
            _write_readme(summary, report_path, reference_dir)
    except ConfigError as exc:
        _fail(str(exc))
    for err in summary.errors:
        say(f"error: {err}")
    raise typer.Exit(0 if summary.ok else 1)


@app.command()
def report(configs: Path = CONFIGS_OPT,
           runs: Path = RUNS_OPT,
           figures: Path = FIGURES_OPT,
           report_path: Path = REPORT_OPT,
           reference_dir: Optional[Path] = REFERENCE_DIR_OPT,
           readme: bool = README_OPT):
    """Regenerate figures/ and REPORT.md from the runs already in runs/ (never simulates)."""
    from repro.reproduce import reproduce_all

    try:
        summary = reproduce_all(configs, runs, figures, report_path, reference_dir, run=False, log=say)
        if readme:
            _write_readme(summary, report_path, reference_dir)
    except ConfigError as exc:
        _fail(str(exc))
    raise typer.Exit(0 if summary.ok else 1)


def _write_readme(summary, report_path: Path, reference_dir: Optional[Path]) -> None:
    """README.md's results block from the same runs and figures as the report (repro.report.write_readme)."""
    from repro.report import write_readme

    path = write_readme(summary.jobs, summary.figures, REPO_ROOT / "README.md", report_path, reference_dir, summary.entries)
    say(f"wrote the results block of {path.name}")


@app.command()
def regress(name: str = typer.Argument("all", help="config name (configs/NAME.yaml), or all"),
            update: bool = typer.Option(False, "--update", help="rerun NAME and store it as its reference: the only way one is written"),
            duration: Optional[float] = typer.Option(None, "--duration", min=0.0, help="run only S seconds and compare the reference's first S seconds"),
            reference_dir: Optional[Path] = REFERENCE_DIR_OPT,
            runs: Optional[Path] = typer.Option(None, "--runs", metavar="DIR", help="keep the reruns in DIR/NAME (default: a temporary folder, removed)")):
    """Rerun configs and compare them with data/reference/NAME.csv.gz; exit 1 on a mismatch, 2 without a reference."""
    from repro.errors import TraceMismatch
    from repro.regress import REFERENCE_PERIOD, ReferenceMissing, regress as run_regress, update_reference
    from repro.reproduce import discover_configs

    try:
        known = discover_configs(CONFIG_DIR)
    except ConfigError as exc:
        _fail(str(exc))
    if name != "all" and name not in known:
        _fail(f"regress {name!r}: no configs/{name}.yaml (known: {', '.join(known)}, all)")
    if update:
        if name == "all" or duration is not None:
            _fail("--update takes one config name and no --duration: a reference is one full run, made deliberately")
        say(f"{name}: running {known[name].relative_to(REPO_ROOT)} for its full duration to make its reference")
        try:
            path, old, meta = update_reference(name, reference_dir, runs_dir=runs)
        except ReproError as exc:
            _fail(str(exc))
        if old is not None:
            say(f"{name}: replacing the previous reference; " + ("the new run matches it" if old.ok else "the new run differs from it:"))
            if not old.ok:
                typer.echo("\n".join(old.lines()))
        warn = "" if meta["status"] == "ok" else f" (WARNING: the run {meta['status']}: {meta.get('fall_reason')})"
        say(f"wrote {path} and {path.with_suffix('').with_suffix('.json')}: {meta['t_end']:g} s at {1 / REFERENCE_PERIOD:g} Hz, "
            f"status {meta['status']}{warn}")
        raise typer.Exit(0)
    code = 0
    for n in (known if name == "all" else [name]):
        span = f"the first {duration:g} s" if duration is not None else "its full duration"
        say(f"{n}: rerunning configs/{n}.yaml for {span} and comparing with its reference")
        try:
            cmp = run_regress(n, reference_dir, duration=duration, runs_dir=runs)
            typer.echo("\n".join(cmp.lines()))
        except TraceMismatch as exc:
            typer.echo(str(exc))
            code = max(code, 1)
        except ReferenceMissing as exc:
            typer.echo(f"error: {exc}", err=True)
            code = 2
        except ReproError as exc:
            _fail(str(exc))
    raise typer.Exit(code)


@app.command()
def bench(json_out: Optional[Path] = typer.Option(None, "--json", help="also write the figures as JSON to this file"),
          steps: int = typer.Option(1000, "--steps", min=1, help="world.step() calls per bare-step measurement"),
          repeats: int = typer.Option(3, "--repeats", min=1, help="measurements per figure (the median is reported)"),
          duration: float = typer.Option(2.0, "--duration", min=0.001, help="simulated seconds of each timed run, s"),
          only: Optional[List[str]] = typer.Option(None, "--only", help="time only these configs (repeatable), e.g. --only squat"),
          qp_runs: int = typer.Option(3, "--qp-runs", min=0, help="identical runs of each QP timing case (0: no QP timing)"),
          qp_duration: Optional[float] = typer.Option(None, "--qp-duration", min=0.001, help="shorten each QP timing case to this many s")):
    """Time bare DART steps, the closed loop, a control tick and each config's real-time factor."""
    from repro.bench import format_table, run_bench, write_json

    try:
        result = run_bench(steps=steps, repeats=repeats, duration=duration, only=only or None, qp_runs=qp_runs,
                           qp_duration=qp_duration)
    except (ConfigError, ModelError) as exc:
        _fail(str(exc))
    typer.echo(format_table(result))
    if json_out is not None:
        write_json(result, json_out)
        say(f"wrote {json_out}")


@app.command()
def passivity(run: Path = typer.Argument(..., help="a run folder with trace.csv and meta.json, e.g. runs/stand_push"),
              json_out: Optional[Path] = typer.Option(None, "--json", help="write the certificate as JSON to this file"),
              figure: Optional[Path] = typer.Option(None, "--figure", help="write S, the supplied energy and D as a PNG")):
    """Passivity certificate of a run (repro.passivity): storage S, supply, D(t) >= -tol; exit 1 when not passive."""
    from repro.passivity import certify_run, write_json

    if not (run / "trace.csv").is_file() or not (run / "meta.json").is_file():
        _fail(f"{run}: not a run folder (needs trace.csv and meta.json)")
    say(f"read {run / 'trace.csv'} and {run / 'meta.json'}")
    cert = certify_run(run)
    s = cert.summary
    typer.echo(f"passive: {str(s['passive']).lower()}")
    typer.echo(f"min D: {s['min_D_J']:.4g} J at t = {s['t_min_D_s']:.3f} s (D measured from t0 = {s['t0_s']:.3f} s)")
    typer.echo(f"margin: {s['margin_J']:.4g} J (min of D + tol; tol {s['tolerance_J']:.3g} J there)")
    typer.echo(f"supplied: {s['supply_total_J']:.4g} J (push {s['push_work_J']:.4g} J); D at the end {s['D_end_J']:.4g} J")
    if s["cause"]:
        typer.echo(f"cause: {s['cause']}")
    if json_out is not None:
        write_json(cert, json_out)
        say(f"wrote {json_out}")
    if figure is not None:
        from repro.plots.passivity import passivity_figure

        passivity_figure(cert, figure, s["run"].get("name") or run.name)
        say(f"wrote {figure}")
    raise typer.Exit(0 if s["passive"] else 1)


@app.command("return-map")
def return_map(runs: Path = typer.Option(REPO_ROOT / "runs" / "return_map", "--runs", help="folder of the pushed walking runs (reused when present)")):
    """The walking gaits' step-to-step map in forward speed after small pushes (repro.return_map): data/studies/, figures/."""
    from repro.return_map import study

    study(root=runs, log=say)


def main() -> None:  # pragma: no cover
    app()


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
