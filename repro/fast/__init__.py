"""The compiled loop (``sim.loop: compiled``, issue 9): kinematics, contact and the paper's controller in numba.

The Python modules of ``repro.control``, ``repro.model`` and ``repro.sim`` are the reference;
this package computes the same quantities, compiled, for the configs it supports, and the tests
hold it to them (tests/test_compiled_*.py).
"""


def unsupported_reason(cfg) -> str | None:
    """The first field of ``cfg`` that ``sim.loop: compiled`` does not run, as 'field = value (why)', or None."""
    if cfg.sim.contact.model != "corner_springs":
        return f"sim.contact.model = {cfg.sim.contact.model} (the compiled loop has the corner springs only)"
    if cfg.controller.distribution != "pinv":
        return f"controller.distribution = {cfg.controller.distribution} (the compiled controller has eq. 10's pseudo-inverse only)"
    s = cfg.scenario
    if s.type not in ("squat", "stand_push"):
        return f"scenario.type = {s.type} (floating points, eq. 14; compiled: squat, stand_push on both feet)"
    if s.type == "stand_push" and s.support != "both":
        return f"scenario.support = {s.support} (floating points, eq. 14: the lifted sole)"
    return None
