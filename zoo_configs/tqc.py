# TQC + HER through the planner (sb3_plan.zoo.tqc: reasoned settings, not tuned):
#   python -m rl_zoo3.train --algo tqc --env sb3_plan/FetchStack2-v0 --gym-packages sb3_plan \
#       --conf-file zoo_configs/tqc.py
from sb3_plan.zoo import hyperparams as _hyperparams

hyperparams = _hyperparams("tqc")
