"""The ground: a flat plane whose top face is at world height ``GROUND_Z``.

Defined once here and read by every part that needs the ground's height: both contact backends
(the corner springs of ``repro.sim.contact``, in both loops, DART's box in
``repro.sim.dart_contact``), the controller's ZMP height (footnote 2, ``repro.control.gaf`` and
``repro.control.controller``), the initial pose (``repro.model.pose.stand``) and the springs'
potential in ``repro.passivity``.
"""
GROUND_Z = 0.0  # m, world z of the ground's surface
