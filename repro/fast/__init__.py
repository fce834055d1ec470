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
    if cfg.scenario.type not in ("squat", "stand_push", "reach"):
        return (f"scenario.type = {cfg.scenario.type} (its references read the last tick's Command; "
                "compiled: squat, stand_push, reach)")
    return None
