"""The compiled loop (``sim.loop: compiled``): kinematics and contact in numba, around the paper's controller.

The controller's laws are written once, as numba kernels in their layers' modules
(repro/control/*.py), and composed by one compiled tick (``repro.control.controller.tick_forces`` and
``tick_torques``) that both loops call: the Python loop with a state sensed from DART
(``Controller.sense``), this package's loop (``repro.fast.loop``) with the state of its own compiled
kinematics (``repro.fast.kinematics``) and either contact: the corner springs of ``repro.sim.contact``
(compiled, in the step) or DART's constraint contact (``repro.sim.dart_contact``, read after each
``world.step()``). Every scenario and both distributions run here (the QP step, one compiled call,
between the tick's two parts); the perturbations that give the controller its own model run in the Python loop
only (``unsupported_reason``).

numba's on-disk cache is keyed on the sources of every file with compiled code (``repro.jit``).
"""
from repro.jit import cache_dir as _cache_dir  # noqa: F401  (sets numba's cache folder before any kernel)


def unsupported_reason(cfg) -> str | None:
    """The first field of ``cfg`` that ``sim.loop: compiled`` does not run, as 'field = value (why)', or None."""
    from repro.sim.perturb import compiled_unsupported
    return compiled_unsupported(cfg)
