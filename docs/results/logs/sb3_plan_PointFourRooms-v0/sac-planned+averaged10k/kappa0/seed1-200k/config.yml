sb3_plan/PointFourRooms-v0:
  batch_size: 256
  buffer_size: 1000000
  callback:
  - sb3_plan.callbacks.SubgoalMetricsCallback:
      log_path: /work/main/runs/grid/sb3_plan_PointFourRooms-v0/sac-planned+averaged10k/kappa0/seed1/subgoals.csv
  - sb3_plan.callbacks.PrunedCheckpointCallback:
      keep_replay_buffers: 2
      save_freq: 50000
      save_path: /work/main/runs/grid/sb3_plan_PointFourRooms-v0/sac-planned+averaged10k/kappa0/seed1/checkpoints
      save_replay_buffer: true
      save_vecnormalize: true
  - sb3_plan.callbacks.AveragedActorCallback:
      horizon: 10000
  ent_coef: auto
  env_wrapper:
  - sb3_plan.wrappers.ObservationNoiseWrapper:
      kappa: 0.0
  - sb3_plan.wrappers.PlannerSubgoalWrapper: {}
  gamma: 0.98
  gradient_steps: 210
  learning_rate: 0.001
  learning_starts: 1000
  monitor_kwargs: dict(info_keywords=('is_success',))
  n_timesteps: 400000.0
  normalize: '{''norm_obs'': True, ''norm_reward'': False}'
  policy: MultiInputPolicy
  policy_kwargs: dict(net_arch=[48, 48, 48])
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: dict(goal_selection_strategy='future', n_sampled_goal=4)
  tau: 0.05
  train_freq:
  - 1
  - episode
