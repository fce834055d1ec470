"""`python -m repro.mutations`'s command line: --help and --list return at once, --only selects, bad input is refused."""
import subprocess
import sys

import pytest

from repro import mutations
from repro.run import REPO_ROOT


def test_help_and_list_run_nothing():
    """--help used to start the whole 10 min run; now it prints the options and exits 0 (so does --list)."""
    for flag in ("--help", "--list"):
        p = subprocess.run([sys.executable, "-m", "repro.mutations", flag], capture_output=True, text=True,
                           timeout=60, cwd=REPO_ROOT)
        assert p.returncode == 0 and "sign mutations caught" not in p.stdout
    assert "--only" in subprocess.run([sys.executable, "-m", "repro.mutations", "--help"], capture_output=True,
                                      text=True, timeout=60, cwd=REPO_ROOT).stdout


def test_only_selects_by_term():
    _, chosen = mutations.parse_args(["--only", "eq. 12"])
    assert chosen and all("eq. 12" in m.term for m in chosen) and len(chosen) < len(mutations.MUTANTS)
    _, every = mutations.parse_args([])
    assert every == mutations.MUTANTS


def test_an_unknown_term_is_refused():
    with pytest.raises(SystemExit) as exc:
        mutations.parse_args(["--only", "no such term"])
    assert exc.value.code == 2


def test_every_mutants_text_occurs_once_in_its_file():
    """Each mutant's text is in its file exactly once, so a refactor that moves a term fails here, in the suite, and
    not only in the 2-minute `make mutations` (a rewrite of posture_torques once left the flight hold's text stale);
    and its negated text differs from it."""
    for m in mutations.MUTANTS:
        text = (REPO_ROOT / m.path).read_text()
        assert mutations.patch(text, m) != text, m.term  # patch raises unless the text occurs exactly once
