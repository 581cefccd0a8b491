# The plain-HER baseline: zoo_configs/ddpg.py without the planner (the env's own goal, the same DDPG).
from sb3_plan.zoo import hyperparams as _hyperparams

hyperparams = _hyperparams("ddpg", planned=False)
