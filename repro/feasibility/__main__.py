"""``python -m repro.feasibility``: write the tables of what Fig. 11's schedule asks of model I to runs/feasibility/."""
from __future__ import annotations

from repro.config import load_config
from repro.feasibility import nlp
from repro.feasibility.core import CONFIG, CONFIG_SET, ROOT, SwingModel, lipm_table, speed_table, swing_table
from repro.model.robot import load_robot
from repro.sim.perturb import torque_limits
from repro.traces import atomic_write


def main() -> int:
    """Write runs/feasibility/feasibility_lipm.csv, _swing, _speed, _steps and _recovery (the last two are
    ``repro.feasibility.nlp``'s trajectory optimisations: about 5 and 25 min); ``make evaluation`` copies them to
    data/studies/, from which REPORT.md's subsection and figure are made."""
    cfg = load_config(ROOT / CONFIG, list(CONFIG_SET))
    out = ROOT / "runs" / "feasibility"
    lipm = lipm_table(cfg)
    robot = load_robot(cfg.model)
    model = SwingModel(robot)
    swing = swing_table(model, cfg.scenario.com_height)
    speed = speed_table(model, cfg.scenario.com_height)
    efforts = dict(zip(robot.joint_names, torque_limits(robot, 1.0)))
    planar = nlp.PlanarModel(robot.path)
    steps = nlp.steps_table(planar, efforts, cfg.scenario.com_height, cfg.sim.contact.friction)
    recovery = nlp.recovery_table(planar, efforts, cfg.scenario.com_height, cfg.sim.contact.friction)
    for name, df in (("feasibility_lipm", lipm), ("feasibility_swing", swing), ("feasibility_speed", speed),
                     ("feasibility_steps", steps), ("feasibility_recovery", recovery)):
        atomic_write(out / f"{name}.csv", lambda tmp, df=df: df.to_csv(tmp, index=False))
        print(f"wrote {out / name}.csv")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
