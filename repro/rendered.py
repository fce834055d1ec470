"""Figures drawn again only when what they are drawn from changed: ``RenderCache`` and ``cached_figure``.

A folder's ``rendered.json`` holds, per name, the key its files were drawn from (the SHA-256 of the inputs,
every repro source file and the installed versions) and each file's SHA-256, in the order they were
drawn; a figure whose key matches and whose files are there unchanged is not drawn again. matplotlib's Agg
output and the GIF writer are deterministic (the committed figures come out byte-identical), so this saves
only time. ``repro reproduce-all`` keys a config's figures and movie on its traces
(``repro.reproduce.render_key``); the report's study figures (``repro.robustness``, ``repro.evaluation``)
on the tables they plot.
"""
from __future__ import annotations

import hashlib
import json
import platform
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Callable

PACKAGE = Path(__file__).resolve().parent
RENDERED_FILE = "rendered.json"


def file_sha(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def digest(obj) -> str:
    """SHA-256 (hex) of ``obj`` as sorted JSON."""
    return hashlib.sha256(json.dumps(obj, sort_keys=True).encode()).hexdigest()


def sources_digest(package: Path = PACKAGE) -> str:
    """SHA-256 of every repro source file's path and content."""
    h = hashlib.sha256()
    for p in sorted(Path(package).rglob("*.py")):
        if "__pycache__" not in p.parts:
            h.update(p.relative_to(package).as_posix().encode() + b"\0" + hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()


def dependency_versions() -> dict[str, str]:
    """Python's version and ``name: version`` of every installed distribution."""
    return dict(_dependency_versions())


@lru_cache(maxsize=1)
def _dependency_versions() -> tuple:
    out = {"python": platform.python_version()}
    for d in metadata.distributions():
        name = d.metadata["Name"]
        if name:
            out[name.lower()] = d.version
    return tuple(sorted(out.items()))



class RenderCache:
    """``out_dir/rendered.json``: per config, the ``render_key`` its files in ``out_dir`` were drawn from, and the files
    (path relative to ``out_dir``, SHA-256) in the order the figure function returned them (the report's order)."""

    def __init__(self, out_dir: Path, force: bool = False):
        self.out_dir, self.path, self.force = Path(out_dir), Path(out_dir) / RENDERED_FILE, force
        try:
            self.entries = json.loads(self.path.read_text())
        except (OSError, ValueError):
            self.entries = {}
        self.changed = False

    def reuse(self, name: str, key: str | None) -> list[Path] | None:
        """The files drawn for ``name`` from ``key``, when each is there unchanged; else None (draw them)."""
        entry = self.entries.get(name)
        if self.force or key is None or not entry or entry.get("key") != key:
            return None
        paths = [self.out_dir / rel for rel, _ in entry["files"]]
        if not all(p.is_file() and file_sha(p) == sha for p, (_, sha) in zip(paths, entry["files"])):
            return None
        return paths

    def record(self, name: str, key: str | None, paths: list[Path]) -> None:
        if key is None:
            self.entries.pop(name, None)
        else:
            self.entries[name] = {"key": key, "files": [[Path(p).resolve().relative_to(self.out_dir.resolve()).as_posix(),
                                                         file_sha(p)] for p in paths]}  # in the figure's order
        self.changed = True

    def save(self) -> None:
        if self.changed:
            from repro.traces import write_meta  # atomic, sorted JSON

            write_meta(self.path, self.entries)



def cached_figure(out: Path, inputs, draw: Callable[[Path], Path]) -> Path:
    """``draw(out)`` unless ``out``'s folder's ``RenderCache`` holds it drawn from the same ``inputs`` (any JSON-able
    value: the plotted table as CSV text, the spec), sources and versions; returns the figure's path."""
    out = Path(out)
    cache = RenderCache(out.parent)
    key = digest({"inputs": inputs, "sources": sources_digest(), "dependencies": dependency_versions()})
    if cache.reuse(out.name, key) is None:
        cache.record(out.name, key, [Path(draw(out))])
        cache.save()
    return out
