"""The compiled loop (``sim.loop: compiled``, issue 9): kinematics, contact and the paper's controller in numba.

The Python modules of ``repro.control``, ``repro.model`` and ``repro.sim`` are the reference;
this package computes the same quantities, compiled, for the configs it supports, and the tests
hold it to them (tests/test_compiled_*.py). Every scenario and both distributions run (the QP in
Python between the tick's two compiled parts); floating points on two bodies or on another body
than a foot stop the run with a ConfigError when a scenario asks for them.
"""


def unsupported_reason(cfg) -> str | None:
    """The first field of ``cfg`` that ``sim.loop: compiled`` does not run, as 'field = value (why)', or None."""
    if cfg.sim.contact.model != "corner_springs":
        return f"sim.contact.model = {cfg.sim.contact.model} (the compiled loop has the corner springs only)"
    from repro.sim.perturb import compiled_unsupported
    return compiled_unsupported(cfg)
