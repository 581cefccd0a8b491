# TQC + HER through the planner: an alternative to the paper's DDPG with fewer gradient steps per
# env step (1 per 5) than rl-zoo3's Fetch defaults, chosen for the 2-core machine. These settings
# are reasoned, not tuned: no sweep has been run on them yet. The Fetch tasks' planners check the
# subgoal's atoms (reach_requires_atoms), as in ddpg.yml.
#   python -m rl_zoo3.train --algo tqc --env sb3_plan/FetchStack2-v0 --gym-packages sb3_plan \
#       --conf-file zoo_configs/tqc.yml

FetchPickAndPlace-v4:
  env_wrapper:
    - sb3_plan.wrappers.ObservationNoiseWrapper:
        kappa: 0.0
    - sb3_plan.wrappers.PlannerSubgoalWrapper:
        domain: blocks
        domain_kwargs: {n_blocks: 1}
        reach_requires_atoms: true
  callback:
    - sb3_plan.callbacks.SubgoalMetricsCallback
  monitor_kwargs: "dict(info_keywords=('is_success',))"
  policy: 'MultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.98  # 1 - 1/50
  train_freq: [1, "episode"]
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[256, 256, 256], n_critics=2)"
  learning_rate: !!float 1e-3
  batch_size: 512
  tau: 0.05
  buffer_size: 250000
  learning_starts: 1000
  ent_coef: 'auto'
  gradient_steps: 10  # 1 per 5 env steps
  normalize: "{'norm_obs': True, 'norm_reward': False}"

sb3_plan/FetchStack1-v0:
  env_wrapper:
    - sb3_plan.wrappers.ObservationNoiseWrapper:
        kappa: 0.0
    - sb3_plan.wrappers.PlannerSubgoalWrapper:
        domain: blocks
        domain_kwargs: {n_blocks: 1, gripper_in_goal: true}
        reach_requires_atoms: true
  callback:
    - sb3_plan.callbacks.SubgoalMetricsCallback
  monitor_kwargs: "dict(info_keywords=('is_success',))"
  policy: 'MultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.98  # 1 - 1/50
  train_freq: [1, "episode"]
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[256, 256, 256], n_critics=2)"
  learning_rate: !!float 1e-3
  batch_size: 512
  tau: 0.05
  buffer_size: 250000
  learning_starts: 1000
  ent_coef: 'auto'
  gradient_steps: 10  # 1 per 5 env steps
  normalize: "{'norm_obs': True, 'norm_reward': False}"

sb3_plan/FetchStack2-v0:
  env_wrapper:
    - sb3_plan.wrappers.ObservationNoiseWrapper:
        kappa: 0.0
    - sb3_plan.wrappers.PlannerSubgoalWrapper:
        domain: blocks
        domain_kwargs: {n_blocks: 2, gripper_in_goal: true}
        reach_requires_atoms: true
  callback:
    - sb3_plan.callbacks.SubgoalMetricsCallback
  monitor_kwargs: "dict(info_keywords=('is_success',))"
  policy: 'MultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99  # 1 - 1/100
  train_freq: [1, "episode"]
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[256, 256, 256], n_critics=2)"
  learning_rate: !!float 1e-3
  batch_size: 512
  tau: 0.05
  buffer_size: 500000
  learning_starts: 1000
  ent_coef: 'auto'
  gradient_steps: 20  # 1 per 5 env steps
  normalize: "{'norm_obs': True, 'norm_reward': False}"

sb3_plan/FetchStack3-v0:
  env_wrapper:
    - sb3_plan.wrappers.ObservationNoiseWrapper:
        kappa: 0.0
    - sb3_plan.wrappers.PlannerSubgoalWrapper:
        domain: blocks
        domain_kwargs: {n_blocks: 3, gripper_in_goal: true}
        reach_requires_atoms: true
  callback:
    - sb3_plan.callbacks.SubgoalMetricsCallback
  monitor_kwargs: "dict(info_keywords=('is_success',))"
  policy: 'MultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99333  # 1 - 1/150
  train_freq: [1, "episode"]
  n_timesteps: !!float 4e5
  policy_kwargs: "dict(net_arch=[256, 256, 256], n_critics=2)"
  learning_rate: !!float 1e-3
  batch_size: 512
  tau: 0.05
  buffer_size: 750000
  learning_starts: 1000
  ent_coef: 'auto'
  gradient_steps: 30  # 1 per 5 env steps
  normalize: "{'norm_obs': True, 'norm_reward': False}"

sb3_plan/PointFourRooms-v0:
  env_wrapper:
    - sb3_plan.wrappers.ObservationNoiseWrapper:
        kappa: 0.0
    - sb3_plan.wrappers.PlannerSubgoalWrapper:
        domain: four_rooms
        domain_kwargs: {layout: point}
  callback:
    - sb3_plan.callbacks.SubgoalMetricsCallback
  monitor_kwargs: "dict(info_keywords=('is_success',))"
  policy: 'MultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99857  # 1 - 1/700
  train_freq: [1, "episode"]
  n_timesteps: !!float 4e5
  policy_kwargs: "dict(net_arch=[256, 256, 256], n_critics=2)"
  learning_rate: !!float 1e-3
  batch_size: 512
  tau: 0.05
  buffer_size: 1000000
  learning_starts: 1000
  ent_coef: 'auto'
  gradient_steps: 140  # 1 per 5 env steps
  normalize: "{'norm_obs': True, 'norm_reward': False}"

sb3_plan/FetchToolUse-v0:
  env_wrapper:
    - sb3_plan.wrappers.ObservationNoiseWrapper:
        kappa: 0.0
    - sb3_plan.wrappers.PlannerSubgoalWrapper:
        domain: tool_use
        reach_requires_atoms: true
  callback:
    - sb3_plan.callbacks.SubgoalMetricsCallback
  monitor_kwargs: "dict(info_keywords=('is_success',))"
  policy: 'MultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99  # 1 - 1/100
  train_freq: [1, "episode"]
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[256, 256, 256], n_critics=2)"
  learning_rate: !!float 1e-3
  batch_size: 512
  tau: 0.05
  buffer_size: 500000
  learning_starts: 1000
  ent_coef: 'auto'
  gradient_steps: 20  # 1 per 5 env steps
  normalize: "{'norm_obs': True, 'norm_reward': False}"

sb3_plan/AntFourRooms-v0:
  env_wrapper:
    - sb3_plan.wrappers.ObservationNoiseWrapper:
        kappa: 0.0
    - sb3_plan.wrappers.PlannerSubgoalWrapper:
        domain: four_rooms
        domain_kwargs: {layout: ant, dim: 3, threshold: 0.4, torso_z: 0.55}
  callback:
    - sb3_plan.callbacks.SubgoalMetricsCallback
  monitor_kwargs: "dict(info_keywords=('is_success',))"
  policy: 'MultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99857  # 1 - 1/700
  train_freq: [1, "episode"]
  n_timesteps: !!float 4e5
  policy_kwargs: "dict(net_arch=[256, 256, 256], n_critics=2)"
  learning_rate: !!float 1e-3
  batch_size: 512
  tau: 0.05
  buffer_size: 1000000
  learning_starts: 1000
  ent_coef: 'auto'
  gradient_steps: 140  # 1 per 5 env steps
  normalize: "{'norm_obs': True, 'norm_reward': False}"
