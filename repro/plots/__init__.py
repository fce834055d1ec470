"""Paper figures from traces (never simulating). FIGURES maps a config name to a function
``fig(run_dir, out_dir) -> list[Path]`` that writes that config's figures."""
FIGURES: dict = {}
