sb3_plan/FetchStackMix-v0:
  batch_size: 256
  buffer_size: 750000
  callback:
  - sb3_plan.callbacks.SubgoalMetricsCallback:
      log_path: /work/main/runs/grid/sb3_plan_FetchStackMix-v0/ddpg-entities+hover+from_stack2_hover_1M/kappa0/seed2/subgoals.csv
  - sb3_plan.callbacks.PrunedCheckpointCallback:
      keep_replay_buffers: 2
      save_freq: 25000
      save_path: /work/main/runs/grid/sb3_plan_FetchStackMix-v0/ddpg-entities+hover+from_stack2_hover_1M/kappa0/seed2/checkpoints
      save_replay_buffer: true
      save_vecnormalize: true
  - sb3_plan.curriculum.CarryAgentCallback:
      entities: fetch_blocks
      model_path: /work/main/docs/results/agents/FetchStackMix2-v0_relational_lift_column_hover_1M/seed2/checkpoints/rl_model_700000_steps.zip
      vecnormalize_path: /work/main/docs/results/agents/FetchStackMix2-v0_relational_lift_column_hover_1M/seed2/checkpoints/rl_model_vecnormalize_700000_steps.pkl
  env_kwargs:
    count_env_kwargs:
      1:
        air_target_prob: 0.5
        target_min_distance: 0.0
    domain_kwargs:
      hover: 0.12
      lift: 0.1
    settle_actions: move_o
    settle_steps: 2
  env_wrapper:
  - sb3_plan.wrappers.SubgoalObjectMask:
      column: 0.12
      column_from: 0.085
  gamma: 0.98
  gradient_steps: 15
  learning_rate: 0.001
  learning_starts: 1000
  monitor_kwargs: dict(info_keywords=('is_success',))
  n_timesteps: 400000.0
  noise_std: 0.2
  noise_type: normal
  normalize: '{''norm_obs'': True, ''norm_reward'': False, ''norm_obs_keys'': [''observation'',
    ''achieved_goal'', ''desired_goal'']}'
  policy: sb3_plan.policies.TargetBoundedMultiInputPolicy
  policy_kwargs: dict(net_arch=[256, 256], target_q_bounds=(-50, 0), features_extractor_class=__import__('sb3_plan.extractors',
    fromlist=['x']).EntityExtractor, features_extractor_kwargs=dict(token_layers=(256,),
    embed_dim=128, robot_context=True), action_l2=1.0)
  replay_buffer_class: __import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer
  replay_buffer_kwargs: dict(goal_selection_strategy='future', n_sampled_goal=4)
  tau: 0.05
  train_freq:
  - 50
  - step
