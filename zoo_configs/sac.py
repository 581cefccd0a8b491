# SAC + HER through the planner with DDPG's networks and update ratio (sb3_plan.zoo.sac: a stochastic actor
# with a tuned entropy bonus instead of DDPG's action noise; twin critics, no target clamp; it acts and is
# evaluated with a 10k-step moving average of its actor, AveragedActorCallback):
#   python -m rl_zoo3.train --algo sac --env sb3_plan/PointFourRooms-v0 --gym-packages sb3_plan \
#       --conf-file zoo_configs/sac.py
from sb3_plan.zoo import hyperparams as _hyperparams

hyperparams = _hyperparams("sac")
