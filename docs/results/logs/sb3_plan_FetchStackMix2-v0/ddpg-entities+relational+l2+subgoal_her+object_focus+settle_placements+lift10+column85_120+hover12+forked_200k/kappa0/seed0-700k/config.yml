sb3_plan/FetchStackMix2-v0:
  batch_size: 256
  buffer_size: 500000
  callback:
  - sb3_plan.callbacks.SubgoalMetricsCallback:
      log_path: /work/main/runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+relational+l2+subgoal_her+object_focus+settle_placements+lift10+column85_120+hover12+forked_200k/kappa0/seed0/subgoals.csv
  env_kwargs:
    count_env_kwargs:
      1:
        air_target_prob: 0.5
        target_min_distance: 0.0
    domain_kwargs:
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
  n_timesteps: 200000.0
  noise_std: 0.2
  noise_type: normal
  normalize: '{''norm_obs'': True, ''norm_reward'': False, ''norm_obs_keys'': [''observation'',
    ''achieved_goal'', ''desired_goal'']}'
  policy: sb3_plan.policies.TargetBoundedMultiInputPolicy
  policy_kwargs: dict(net_arch=[256, 256], target_q_bounds=(-50, 0), action_l2=1.0,
    features_extractor_class=__import__('sb3_plan.extractors', fromlist=['x']).EntityExtractor,
    features_extractor_kwargs=dict(token_layers=(256,), embed_dim=128, robot_context=True))
  replay_buffer_class: __import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer
  replay_buffer_kwargs: dict(goal_selection_strategy='future', n_sampled_goal=4)
  tau: 0.05
  train_freq:
  - 50
  - step
