"""Stopping a run at the next control tick on SIGINT (Ctrl-C) or SIGTERM, instead of losing it.

``stop_on_signals()`` turns both signals into a request, ``STOP.signal``, which the loops of
``repro.run`` and ``repro.fast.loop`` read once per control tick: the run then ends with
``status: interrupted`` and its trace up to that moment (shared/CONTRACT.md: exit code 130).
Only the main thread can take signals, so elsewhere (a Dask worker's thread) it does nothing.
"""
from __future__ import annotations

import signal
import threading
from contextlib import contextmanager

SIGNALS = (signal.SIGINT, signal.SIGTERM)
EXIT_INTERRUPTED = 130  # shared/CONTRACT.md (128 + SIGINT, as a shell reports Ctrl-C)


class StopRequest:
    """The signal that asked the current run to stop (None: none did)."""

    def __init__(self):
        self.signal: int | None = None

    @property
    def requested(self) -> bool:
        return self.signal is not None

    def name(self) -> str:
        return signal.Signals(self.signal).name if self.signal is not None else ""


STOP = StopRequest()


@contextmanager
def stop_on_signals():
    """Within the block, SIGINT and SIGTERM set ``STOP.signal`` (the previous handlers come back after)."""
    STOP.signal = None
    if threading.current_thread() is not threading.main_thread():
        yield STOP
        return

    def request(signum, frame):
        STOP.signal = signum

    previous = {s: signal.signal(s, request) for s in SIGNALS}
    try:
        yield STOP
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def raise_on_sigterm() -> None:
    """SIGTERM raises KeyboardInterrupt, as Ctrl-C does, so a command can say one line and exit 130."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, signal.default_int_handler)
