# DDPG + HER through the planner, with the seed paper's settings (../shared/seed/README.md):
# 3 hidden layers of 12 x len(observation) units, lr 1e-3, batch 256, polyak 0.95 (tau 0.05),
# gamma = 1 - 1/T, HER "future" with 4 goals, a buffer of 5000 episodes, Gaussian action noise
# 0.2, and 15 gradient steps after each episode of 50 steps.
# Launch:
#   python -m rl_zoo3.train --algo ddpg --env FetchPickAndPlace-v4 --gym-packages gymnasium_robotics \
#       --conf-file zoo_configs/ddpg.yml

FetchPickAndPlace-v4:
  env_wrapper:
    - sb3_plan.wrappers.PlannerSubgoalWrapper:
        domain: blocks
        domain_kwargs: {n_blocks: 1}
  # rl-zoo3 puts Monitor inside env_wrapper: it sees the task env's own info and reward.
  monitor_kwargs: "dict(info_keywords=('is_success',))"
  n_timesteps: !!float 2e5
  policy: 'MultiInputPolicy'
  policy_kwargs: "dict(net_arch=[300, 300, 300])"  # 12 x 25 observation values
  learning_rate: !!float 1e-3
  batch_size: 256
  tau: 0.05
  gamma: 0.98  # 1 - 1/50
  buffer_size: 250000  # 5000 episodes of 50 steps
  learning_starts: 1000
  noise_type: 'normal'
  noise_std: 0.2
  train_freq: [1, "episode"]
  gradient_steps: 15
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(goal_selection_strategy='future', n_sampled_goal=4)"
