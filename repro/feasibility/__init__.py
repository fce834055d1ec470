"""What Fig. 11's pushes ask of model I, from the model alone (issue 20; docs/walking.md, "What the schedule asks of
model I").

- ``repro.feasibility.core``: the point-mass stepping bound (``lipm_schedule``) and what a swing costs a flat stance
  sole when the CoM's path leaves it out (``swing_budget``), with the tables and the figure REPORT.md shows.
- ``repro.feasibility.nlp``: whether flat-footed steps exist at all, steady and after a push, by trajectory
  optimisation (CasADi, IPOPT).
- ``python -m repro.feasibility`` (``__main__``) writes their tables to runs/feasibility/.
"""
