"""The compiled loop (``sim.loop: compiled``, issue 9): kinematics, contact and the paper's controller in numba.

The Python modules of ``repro.control``, ``repro.model`` and ``repro.sim`` are the reference;
this package computes the same quantities, compiled, for the configs it supports, and the tests
hold it to them (tests/test_compiled_*.py).
"""
