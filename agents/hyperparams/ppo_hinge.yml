# PPO with the shaped (hinge) reward for EDTDeorbit-v0, rl-baselines3-zoo style: keyed by
# env id. Values are plain YAML
# (no Python expressions). Keys that are not PPO arguments are read by agents.config:
# n_envs, n_timesteps, policy, normalize, env_kwargs, obs_indices, reward, eval_*,
# checkpoint_freq.
EDTDeorbit-v0:
  n_envs: 32
  n_timesteps: 4.0e6
  policy: MlpPolicy
  # VecNormalize: observations normalised (clipped at 10), rewards scaled by the running
  # std of the discounted return.
  normalize: {norm_obs: true, norm_reward: true, clip_obs: 10.0, gamma: 0.995}
  # Observation 12 (osculating a above the goal) is dropped: short training episodes
  # never see it below ~0.49, a full deorbit takes it to 0 (out of distribution).
  obs_indices: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13]
  # The shaped alternative (agents/envs.py): deorbit work + tumble penalty, and instead of
  # the quadratic libration term a hinge penalty on |theta|, |phi| beyond 45 deg.
  reward: {kind: hinge, limit_deg: 45.0, weight: 20.0, libration_scale: 0.0}
  # Randomised starts (EnvConfig fields), 3-day training episodes.
  env_kwargs:
    max_episode_steps: 4320
    libration_deg: 10.0
    libration_rate: 0.2
    arg_latitude_deg: [0.0, 360.0]
    greenwich_angle_deg: [0.0, 360.0]
    inclination_deg: [40.0, 70.0]
    epoch_offset_days: [0.0, 100.0]
    f107: [70.0, 150.0]
  n_steps: 256
  batch_size: 2048
  n_epochs: 5
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  policy_kwargs: {net_arch: [64, 64], log_std_init: -1.0, activation_fn: tanh}
  eval_freq: 200000
  eval_envs: 8
  eval_episode_steps: 1440
  checkpoint_freq: 200000
