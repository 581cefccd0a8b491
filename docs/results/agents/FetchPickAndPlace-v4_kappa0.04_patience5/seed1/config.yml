FetchPickAndPlace-v4:
  batch_size: 256
  buffer_size: 250000
  callback:
  - sb3_plan.callbacks.SubgoalMetricsCallback:
      log_path: /work/main/runs/grid/FetchPickAndPlace-v4/ddpg-planned+replan_patience=5/kappa0.04/seed1/subgoals.csv
  - sb3_plan.callbacks.PrunedCheckpointCallback:
      keep_replay_buffers: 2
      save_freq: 25000
      save_path: /work/main/runs/grid/FetchPickAndPlace-v4/ddpg-planned+replan_patience=5/kappa0.04/seed1/checkpoints
      save_replay_buffer: true
      save_vecnormalize: true
  env_wrapper:
  - sb3_plan.wrappers.ObservationNoiseWrapper:
      kappa: 0.04
  - sb3_plan.wrappers.PlannerSubgoalWrapper:
      replan_patience: 5
  gamma: 0.98
  gradient_steps: 15
  learning_rate: 0.001
  learning_starts: 1000
  monitor_kwargs: dict(info_keywords=('is_success',))
  n_timesteps: 200000.0
  noise_std: 0.2
  noise_type: normal
  normalize: '{''norm_obs'': True, ''norm_reward'': False}'
  policy: sb3_plan.policies.TargetBoundedMultiInputPolicy
  policy_kwargs: dict(net_arch=[300, 300, 300], target_q_bounds=(-50, 0))
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: dict(goal_selection_strategy='future', n_sampled_goal=4)
  tau: 0.05
  train_freq:
  - 1
  - episode
