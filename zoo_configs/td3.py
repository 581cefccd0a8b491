# TD3 + HER through the planner with DDPG's settings (sb3_plan.zoo.td3: SB3's twin critics, delayed actor
# updates and target smoothing on the same networks, noise, clamp and update ratio):
#   python -m rl_zoo3.train --algo td3 --env sb3_plan/PointFourRooms-v0 --gym-packages sb3_plan \
#       --conf-file zoo_configs/td3.py
from sb3_plan.zoo import hyperparams as _hyperparams

hyperparams = _hyperparams("td3")
