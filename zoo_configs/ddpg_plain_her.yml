# The plain-HER baselines of zoo_configs/ddpg.yml: the same algorithm, settings (the target
# critic clamped to [-T, 0] included) and budget, no planner.
#   python -m rl_zoo3.train --algo ddpg --env FetchPickAndPlace-v4 --gym-packages gymnasium_robotics sb3_plan \
#       --conf-file zoo_configs/ddpg_plain_her.yml

FetchPickAndPlace-v4:
  env_wrapper:
    - sb3_plan.wrappers.ObservationNoiseWrapper:
        kappa: 0.0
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
