# SAC for EDTDeorbit-v0, rl-baselines3-zoo style: keyed by env id (see ppo.yml for the
# keys read by agents.config rather than by SAC).
EDTDeorbit-v0:
  n_envs: 16
  n_timesteps: 5.0e5
  policy: MlpPolicy
  normalize: {norm_obs: true, norm_reward: true, clip_obs: 10.0, gamma: 0.995}
  obs_indices: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13]
  reward: {kind: paper}
  env_kwargs:
    max_episode_steps: 4320
    libration_deg: 10.0
    libration_rate: 0.2
    arg_latitude_deg: [0.0, 360.0]
    greenwich_angle_deg: [0.0, 360.0]
    inclination_deg: [40.0, 70.0]
    epoch_offset_days: [0.0, 100.0]
    f107: [70.0, 150.0]
  buffer_size: 300000
  learning_starts: 10000
  batch_size: 256
  # one gradient step per vector step of 16 env steps
  train_freq: 1
  gradient_steps: 1
  gamma: 0.995
  tau: 0.005
  learning_rate: 3.0e-4
  ent_coef: auto
  policy_kwargs: {net_arch: [128, 128], activation_fn: relu}
  eval_freq: 100000
  eval_envs: 8
  eval_episode_steps: 1440
  checkpoint_freq: 100000
