"""What Fig. 11's pushes ask of model I, from the model alone (issue 20; docs/walking.md, "What the schedule asks of
model I").

- ``repro.feasibility.core``: the point-mass stepping bound (``lipm_schedule``) and what a swing costs a flat stance
  sole when the CoM's path leaves it out (``swing_budget``), with the tables and the figure REPORT.md shows.
- ``repro.feasibility.nlp``: whether a flat-footed steady step exists at all, by trajectory optimisation (CasADi,
  IPOPT).
- ``python -m repro.feasibility`` (``__main__``) writes their tables to runs/feasibility/.
"""
from repro.feasibility.core import (CONFIG, DISTANCES, G, HOLDS, MAX_STEPS, N_OFFSETS, PAPER_MASS, QUINTIC_PEAK, ROOT,
                                    SOLE_HALF, SPEED_STEP_TIMES, SPEEDS, STEP_TIMES, LipmRun, SwingBudget, SwingModel,
                                    cop_offset, figure, leg_ik, lipm_schedule, lipm_table, normal_force,
                                    schedule_offsets, speed_table, steady_start, swing_budget, swing_path, swing_pose,
                                    swing_table, swing_trajectory)

__all__ = ["CONFIG", "DISTANCES", "G", "HOLDS", "MAX_STEPS", "N_OFFSETS", "PAPER_MASS", "QUINTIC_PEAK", "ROOT",
           "SOLE_HALF", "SPEED_STEP_TIMES", "SPEEDS", "STEP_TIMES", "LipmRun", "SwingBudget", "SwingModel", "cop_offset",
           "figure", "leg_ik", "lipm_schedule", "lipm_table", "normal_force", "schedule_offsets", "speed_table",
           "steady_start", "swing_budget", "swing_path", "swing_pose", "swing_table", "swing_trajectory"]
