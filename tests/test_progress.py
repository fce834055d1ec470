"""Progress when stderr is not a terminal: a plain line about every 10 % of the run or 10 s of wall time (issue 22)."""
from repro.cli import PlainProgress


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


def _drive(steps, wall_per_step):
    lines, clock = [], Clock()
    progress = PlainProgress("squat", emit=lines.append, clock=clock)
    for k in range(steps + 1):
        clock.now = k * wall_per_step
        progress(10.0 * k / steps, 10.0)
    return lines


def test_a_fast_run_says_a_line_every_tenth_of_its_duration():
    lines = _drive(100, 0.01)
    assert len(lines) == 10  # 10 %, 20 %, ..., 100 %
    assert lines[0] == "squat: 1.00 / 10.00 s simulated (10%), wall 0.1 s"
    assert lines[-1].startswith("squat: 10.00 / 10.00 s simulated (100%)")


def test_a_slow_run_says_a_line_about_every_10_s_of_wall_time():
    lines = _drive(1000, 3.0)  # 1 % takes 30 s: the 10 s period decides
    assert len(lines) == 250  # 3000 s of wall time, a line at the first call 10 s or more after the last (every 12 s)
