"""Energy bookkeeping: the robot's mechanical energy against the work done on it.

Over every physics step the change of E = T + m g z_C (kinetic energy plus gravity's potential
energy, J) must equal the work of the non-conservative forces acting on the robot: the joint
torques, the contact forces and the push,

    E(t) - E(0) = W_joints + W_contact + W_push,

each work summed step by step as force . (v_before + v_after) / 2 . dt with the force held over the
step (the joint torques at the joint rates, each corner force at its corner's velocity, the push
at the pelvis origin, where it is applied). The book is one pair of numba kernels (``book_step``
before a physics step, ``book_settle`` once the velocities after it are known), called by both
loops: the compiled loop on its own kinematics (``repro.fast.loop``), the Python loop through
``EnergyBook``, which reads the velocities from DART.

What the book does not see is the work of DART's own constraints (joint position and velocity
limits, and its contact solver under ``sim.contact.model: dart``, whose contact work, and so the
energy flow, is then NaN) and the integration error, so the residual E(t) - E(0) - W measures
exactly those. The integrator's share is known in free fall: DART's semi-implicit Euler step
raises the kinetic energy by m g dt (v_n + v_n+1) / 2 but lowers the potential energy by
m g dt v_n+1, so E drifts by -m g^2 dt^2 / 2 per step (-1.8 J per second of free fall for 75 kg
at 0.5 ms; tests/test_energy.py). Measured: 0.23 J at most over the 10 s corner-spring squat
(0.03 % of its 743 J energy flow) and 0.07-0.09 % in the walking configs up to their first fall;
without ``sim.ankle_damping`` the walking ankles ran into DART's 30 rad/s velocity limit, which
took out 766 J unbooked (docs/walking.md).
"""
from __future__ import annotations


from repro.jit import njit
import numpy as np

from repro.model.robot import Robot

G = 9.81  # m/s^2
COLUMNS = ["energy_change", "work_joints", "work_contact", "work_push", "work_flow"]
"""Trace columns (J, since t = 0): E(t) - E(0); the works of the joint torques (with the joints'
passive damping, ``sim.ankle_damping``, at DART's implicit force -c dq_after), of the contact
forces and of the push on the robot; and the energy flow, the sum over steps of |joint power| +
|contact power| + |push power| times dt, the scale the residual is measured against."""

# The book's state in one float array, so that a numba kernel can update it: the four works (J,
# the trace's work_* columns in order) and the pending step (the one just taken, waiting for the
# velocities after it): a flag, its powers at the velocities before it (W), and whether it pushed.
W_JOINTS, W_CONTACT, W_PUSH, W_FLOW, PENDING, P_J, P_C, P_P, PUSHED = range(9)
BOOK_SIZE = 9


@njit(error_model="python")
def book_settle(book, dt, dq, Vc, v_pelvis, damping, damped, tau0, dq0, F0, push0):
    """Add the pending step's work, with the velocities after it, to the book's works (J); no-op if none is pending.

    With h = dt / 2 (dt the physics step, s) and the step's held joint torques tau0 (N m), joint
    rates dq0 before it (rad/s), corner forces F0 (N, (n_feet*4) x 3) and push0 (N, on the pelvis):

        W_joints  += h (tau0 . dq0 + tau0 . dq) - h sum_j c_j dq_j (dq0_j + dq_j)   (DART's implicit
                     passive damping -c dq_after, c = ``damping`` N m s/rad, when ``damped``)
        W_contact += h (F0 . Vc0 + F0 . Vc)      (Vc the corner velocities after the step, m/s)
        W_push    += h (push0 . v0 + push0 . v_pelvis)   (the pelvis origin's velocity, m/s)
        W_flow    += |dW_joints| + |dW_contact| + |dW_push|

    The powers at the velocities before the step (tau0 . dq0, F0 . Vc0, push0 . v0) are the book's
    pending entries, written by ``book_step``. NaN corner velocities (a contact model that gives
    none) make the contact work and the flow NaN.
    """
    if book[PENDING] == 0.0:
        return
    h = 0.5 * dt
    s = 0.0
    for j in range(dq.shape[0]):
        s += tau0[j] * dq[j]
    w_j = h * (book[P_J] + s)
    if damped:  # DART's damping force is implicit: -c dq_after, at the mean rate
        s = 0.0
        for j in range(dq.shape[0]):
            s += damping[j] * dq[j] * (dq0[j] + dq[j])
        w_j -= h * s
    s = 0.0
    for r in range(F0.shape[0]):
        s += F0[r, 0] * Vc[r, 0] + F0[r, 1] * Vc[r, 1] + F0[r, 2] * Vc[r, 2]
    w_c = h * (book[P_C] + s)
    w_p = 0.0
    if book[PUSHED] != 0.0:
        w_p = h * (book[P_P] + push0[0] * v_pelvis[0] + push0[1] * v_pelvis[1] + push0[2] * v_pelvis[2])
    book[W_JOINTS] += w_j
    book[W_CONTACT] += w_c
    book[W_PUSH] += w_p
    book[W_FLOW] += abs(w_j) + abs(w_c) + abs(w_p)
    book[PENDING] = 0.0


@njit(error_model="python")
def book_step(book, dt, dq, Vc, v_pelvis, damping, damped, tau, F, push, tau0, dq0, F0, push0):
    """Before a physics step: settle the pending step at the current velocities, then pend this one.

    The current joint rates dq (rad/s), corner velocities Vc (m/s) and pelvis origin velocity
    v_pelvis (m/s) are the velocities after the pending step and before this one; tau (N m), F (N)
    and push (N) are this step's held forces, copied into tau0, F0 and push0 (with dq into dq0)
    for ``book_settle``.
    """
    book_settle(book, dt, dq, Vc, v_pelvis, damping, damped, tau0, dq0, F0, push0)
    s = 0.0
    for j in range(dq.shape[0]):
        tau0[j] = tau[j]
        dq0[j] = dq[j]
        s += tau[j] * dq[j]
    book[P_J] = s
    s = 0.0
    for r in range(F.shape[0]):
        for a in range(3):
            F0[r, a] = F[r, a]
        s += F[r, 0] * Vc[r, 0] + F[r, 1] * Vc[r, 1] + F[r, 2] * Vc[r, 2]
    book[P_C] = s
    pushed = push[0] != 0.0 or push[1] != 0.0 or push[2] != 0.0
    book[PUSHED] = 1.0 if pushed else 0.0
    for a in range(3):
        push0[a] = push[a]
    book[P_P] = push[0] * v_pelvis[0] + push[1] * v_pelvis[1] + push[2] * v_pelvis[2] if pushed else 0.0
    book[PENDING] = 1.0


class EnergyBook:
    """The Python loop's energy book: DART's velocities into the kernels; ``step`` before each physics step,
    ``values`` at a log row.

    Per physics step one joint-rate and one pelvis-velocity read from DART and one ``book_step``;
    the corner velocities come with the contact state (``ContactState.velocities``). With DART's
    contact (no corner velocities) the contact work is NaN.
    """

    def __init__(self, robot: Robot, dt: float, contact_model):
        self.robot, self.dt = robot, dt
        self.pelvis = robot.skel.getBodyNode(0)
        # corner springs: corner velocities known; DART's contact: its work is not booked (NaN)
        self.corner_velocities = getattr(contact_model, "corner_velocities", None)
        self.e0 = self.energy()
        skel = robot.skel
        n = skel.getNumDofs() - 6
        self.damping = np.array([skel.getDof(i).getDampingCoefficient() for i in range(6, skel.getNumDofs())])
        self.damped = bool(self.damping.any())  # DART's passive joint damping (sim.ankle_damping)
        self.book = np.zeros(BOOK_SIZE)
        self.tau0, self.dq0, self.push0 = np.zeros(n), np.zeros(n), np.zeros(3)
        self.F0 = None  # the pending step's corner forces, sized at the first step

    def energy(self) -> float:
        """E = T + m g z_C (J)."""
        return float(self.robot.skel.computeKineticEnergy()) + self.robot.mass * G * float(self.robot.com()[2])

    def _velocities(self, corner_velocities, n_corners):
        dq = np.asarray(self.robot.skel.getVelocities())[6:]
        v_pelvis = np.asarray(self.pelvis.getLinearVelocity(), dtype=float)
        Vc = corner_velocities if corner_velocities is not None else np.full((n_corners, 3), np.nan)
        return dq, Vc, v_pelvis

    def step(self, contact, tau: np.ndarray, push: np.ndarray) -> None:
        """Before a physics step with this contact state, joint torques (N m) and push (N)."""
        if self.F0 is None:
            self.F0 = np.zeros(contact.forces.shape)
        dq, Vc, v_pelvis = self._velocities(contact.velocities, len(contact.forces))
        book_step(self.book, self.dt, dq, Vc, v_pelvis, self.damping, self.damped, np.asarray(tau, dtype=float),
                  contact.forces, np.asarray(push, dtype=float), self.tau0, self.dq0, self.F0, self.push0)

    def values(self) -> list[float]:
        """The COLUMNS at the current state (the step just taken settled first)."""
        if self.book[PENDING] != 0.0:
            v = self.corner_velocities() if self.corner_velocities is not None else None
            dq, Vc, v_pelvis = self._velocities(v, len(self.F0))
            book_settle(self.book, self.dt, dq, Vc, v_pelvis, self.damping, self.damped, self.tau0, self.dq0,
                        self.F0, self.push0)
        return [self.energy() - self.e0, *self.book[:4].tolist()]
