"""Paper figures from traces (never simulating): one module per figure, each with ``figures_<config>(run_dir,
out_dir) -> list[Path]``. Which config gets which figure is its scenario's registry entry
(``repro.scenarios.figures()``)."""
