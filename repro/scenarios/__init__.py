"""Registry of scenarios: the config's ``scenario.type`` names one of these."""
from repro.scenarios.reach import Reach
from repro.scenarios.squat import Squat

SCENARIOS = {"squat": Squat, "reach": Reach}
