# DDPG + HER through the planner, with the seed paper's settings (../shared/seed/README.md):
# 3 hidden layers of 12 x len(observation) units, lr 1e-3, batch 256, polyak 0.95 (tau 0.05; SB3
# applies it per gradient step, the authors' code once per episode: docs/results.md, last bullet),
# gamma = 1 - 1/T, HER "future" with 4 goals, a buffer of 5000 episodes, Gaussian action noise
# 0.2, and 15 gradient steps per 50 env steps, run once per episode. The paper's 30 % uniformly
# random actions are the policy's random_action_prob, left at 0 (FetchStack1, one seed: 0 % to
# 150k with them as without; docs/results.md). As in the authors' HER code, the TD
# target is kept inside the returns' range [-T, 0] (-1/(1-gamma)): sb3_plan.policies clamps the
# target critic (FetchPickAndPlace, 2 seeds: >= 90 % with it, at most 85 % without; docs/results.md).
# The Fetch tasks' planners count a subgoal reached only while its atoms hold (reach_requires_atoms,
# docs/wrapper.md): measured on FetchPickAndPlace, 3 seeds, mean evaluation success over 100-200k
# steps 92-93 % against 66-88 % without (docs/results.md); the four-rooms domains have no
# relational atoms for it to check.
# rl-zoo3 wraps Monitor inside env_wrapper: Monitor sees the task env's own info and reward.
# Launch (the README's main job):
#   python -m rl_zoo3.train --algo ddpg --env FetchPickAndPlace-v4 --gym-packages gymnasium_robotics sb3_plan \
#       --conf-file zoo_configs/ddpg.yml
# The noise level is the ObservationNoiseWrapper's kappa (benchmarks/run_grid.py overrides it).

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
  policy: 'sb3_plan.policies.TargetBoundedMultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.98  # 1 - 1/50
  train_freq: [1, "episode"]
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[300, 300, 300], target_q_bounds=(-50, 0))"  # 12 x 25 observation values
  learning_rate: !!float 1e-3
  batch_size: 256
  tau: 0.05
  buffer_size: 250000  # 5000 episodes of 50 steps
  learning_starts: 1000
  noise_type: 'normal'
  noise_std: 0.2
  gradient_steps: 15  # 15 per 50 env steps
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
  policy: 'sb3_plan.policies.TargetBoundedMultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.98  # 1 - 1/50
  train_freq: [1, "episode"]
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[300, 300, 300], target_q_bounds=(-50, 0))"  # 12 x 25 observation values
  learning_rate: !!float 1e-3
  batch_size: 256
  tau: 0.05
  buffer_size: 250000  # 5000 episodes of 50 steps
  learning_starts: 1000
  noise_type: 'normal'
  noise_std: 0.2
  gradient_steps: 15  # 15 per 50 env steps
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
  policy: 'sb3_plan.policies.TargetBoundedMultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99  # 1 - 1/100
  train_freq: [1, "episode"]
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[480, 480, 480], target_q_bounds=(-100, 0))"  # 12 x 40 observation values
  learning_rate: !!float 1e-3
  batch_size: 256
  tau: 0.05
  buffer_size: 500000  # 5000 episodes of 100 steps
  learning_starts: 1000
  noise_type: 'normal'
  noise_std: 0.2
  gradient_steps: 30  # 15 per 50 env steps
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
  policy: 'sb3_plan.policies.TargetBoundedMultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99333  # 1 - 1/150
  train_freq: [1, "episode"]
  n_timesteps: !!float 4e5
  policy_kwargs: "dict(net_arch=[660, 660, 660], target_q_bounds=(-150, 0))"  # 12 x 55 observation values
  learning_rate: !!float 1e-3
  batch_size: 256
  tau: 0.05
  buffer_size: 750000  # 5000 episodes of 150 steps
  learning_starts: 1000
  noise_type: 'normal'
  noise_std: 0.2
  gradient_steps: 45  # 15 per 50 env steps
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
  policy: 'sb3_plan.policies.TargetBoundedMultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99857  # 1 - 1/700
  train_freq: [1, "episode"]
  n_timesteps: !!float 4e5
  policy_kwargs: "dict(net_arch=[48, 48, 48], target_q_bounds=(-700, 0))"  # 12 x 4 observation values
  learning_rate: !!float 1e-3
  batch_size: 256
  tau: 0.05
  buffer_size: 1000000  # 5000 episodes of 700 steps (capped at 1e6)
  learning_starts: 1000
  noise_type: 'normal'
  noise_std: 0.2
  gradient_steps: 210  # 15 per 50 env steps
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
  policy: 'sb3_plan.policies.TargetBoundedMultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99  # 1 - 1/100
  train_freq: [1, "episode"]
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[336, 336, 336], target_q_bounds=(-100, 0))"  # 12 x 28 observation values
  learning_rate: !!float 1e-3
  batch_size: 256
  tau: 0.05
  buffer_size: 500000  # 5000 episodes of 100 steps
  learning_starts: 1000
  noise_type: 'normal'
  noise_std: 0.2
  gradient_steps: 30  # 15 per 50 env steps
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
  policy: 'sb3_plan.policies.TargetBoundedMultiInputPolicy'
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
  gamma: 0.99857  # 1 - 1/700
  train_freq: [1, "episode"]
  n_timesteps: !!float 4e5
  policy_kwargs: "dict(net_arch=[324, 324, 324], target_q_bounds=(-700, 0))"  # 12 x 27 observation values
  learning_rate: !!float 1e-3
  batch_size: 256
  tau: 0.05
  buffer_size: 1000000  # 5000 episodes of 700 steps (capped at 1e6)
  learning_starts: 1000
  noise_type: 'normal'
  noise_std: 0.2
  gradient_steps: 210  # 15 per 50 env steps
  normalize: "{'norm_obs': True, 'norm_reward': False}"
