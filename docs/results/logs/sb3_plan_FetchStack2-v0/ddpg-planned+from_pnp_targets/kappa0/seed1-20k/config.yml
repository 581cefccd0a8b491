sb3_plan/FetchStack2-v0:
  batch_size: 256
  buffer_size: 500000
  callback:
  - sb3_plan.callbacks.SubgoalMetricsCallback:
      log_path: /work/main/runs/grid/sb3_plan_FetchStack2-v0/ddpg-planned+from_pnp_targets/kappa0/seed1/subgoals.csv
  - stable_baselines3.common.callbacks.CheckpointCallback:
      save_freq: 25000
      save_path: /work/main/runs/grid/sb3_plan_FetchStack2-v0/ddpg-planned+from_pnp_targets/kappa0/seed1/checkpoints
      save_replay_buffer: true
      save_vecnormalize: true
  - sb3_plan.transfer.InitFromCallback:
      layout: fetch_blocks
      model_path: /work/main/runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+pnp_targets/kappa0/seed1/checkpoints/rl_model_200000_steps.zip
      vecnormalize_path: /work/main/runs/grid/sb3_plan_FetchStack1-v0/ddpg-planned+pnp_targets/kappa0/seed1/checkpoints/rl_model_vecnormalize_200000_steps.pkl
  env_wrapper:
  - sb3_plan.wrappers.ObservationNoiseWrapper:
      kappa: 0.0
  - sb3_plan.wrappers.PlannerSubgoalWrapper: {}
  gamma: 0.99
  gradient_steps: 30
  learning_rate: 0.001
  learning_starts: 1000
  monitor_kwargs: dict(info_keywords=('is_success',))
  n_timesteps: 200000.0
  noise_std: 0.2
  noise_type: normal
  normalize: '{''norm_obs'': True, ''norm_reward'': False}'
  policy: sb3_plan.policies.TargetBoundedMultiInputPolicy
  policy_kwargs: dict(net_arch=[480, 480, 480], target_q_bounds=(-100, 0))
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: dict(goal_selection_strategy='future', n_sampled_goal=4)
  tau: 0.05
  train_freq:
  - 1
  - episode
