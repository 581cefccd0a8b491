# DDPG + HER through the planner with the seed paper's settings, for every task of sb3_plan.zoo
# (the formulas in each task's episode length and observation size are written there, once):
#   python -m rl_zoo3.train --algo ddpg --env FetchPickAndPlace-v4 --gym-packages gymnasium_robotics sb3_plan \
#       --conf-file zoo_configs/ddpg.py
from sb3_plan.zoo import hyperparams as _hyperparams

hyperparams = _hyperparams("ddpg")
