sb3_plan/FetchToolUse-v0:
  batch_size: 256
  buffer_size: 500000
  callback:
  - sb3_plan.callbacks.SubgoalMetricsCallback:
      log_path: /work/main/runs/grid/sb3_plan_FetchToolUse-v0/ddpg-planned+mlp+l2+subgoal_her+gamma98+shared_goals+between_fingers+latch+hold10+detour+legs15+pull_stage+plan_steps+grip4/kappa0/seed2/subgoals.csv
  - sb3_plan.goal_normalization.SharedGoalStatistics
  - sb3_plan.callbacks.PlanStepCurriculum:
      threshold: 0.5
      window: 30
  env_wrapper:
  - sb3_plan.wrappers.GripperLatchWrapper
  - sb3_plan.wrappers.ObservationNoiseWrapper:
      kappa: 0.0
  - sb3_plan.wrappers.PlannerSubgoalWrapper:
      domain_kwargs:
        detour: 0.2
        grasp: true
        pull_step: 0.15
        thresholds:
          fingers: 0.01
          gripper: 0.04
  - sb3_plan.wrappers.ScriptedStartWrapper:
      controller: fetch_rake
      max_steps: 75
      min_steps: 1
  gamma: 0.98
  gradient_steps: 7
  learning_rate: 0.001
  learning_starts: 1000
  monitor_kwargs: dict(info_keywords=('is_success',))
  n_timesteps: 200000.0
  noise_std: 0.2
  noise_type: normal
  normalize: '{''norm_obs'': True, ''norm_reward'': False}'
  policy: sb3_plan.policies.TargetBoundedMultiInputPolicy
  policy_kwargs: dict(net_arch=[348, 348, 348], target_q_bounds=(-50, 0), action_l2=1.0)
  replay_buffer_class: __import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer
  replay_buffer_kwargs: dict(goal_selection_strategy='future', n_sampled_goal=4)
  tau: 0.05
  train_freq:
  - 10
  - step
