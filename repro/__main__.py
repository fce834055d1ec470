"""``python -m repro``: the same CLI as the ``repro`` command."""
from repro.cli import main

main()
