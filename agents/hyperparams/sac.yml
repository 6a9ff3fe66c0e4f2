# SAC for EDTDeorbit-v0 in rl-baselines3-zoo's format (see ppo.yml):
#   python -m rl_zoo3.train --algo sac --env EDTDeorbit-v0 --gym-packages edt_gym \
#       --conf-file agents/hyperparams/sac.yml
EDTDeorbit-v0:
  n_envs: 16
  n_timesteps: !!float 5e5
  policy: MlpPolicy
  normalize: "dict(norm_obs=True, norm_reward=True, clip_obs=10.0)"
  env_wrapper:
    - edt_gym.wrappers.SelectObservation:
        indices: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13]
  env_kwargs: &training-starts
    reward: paper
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
  learning_rate: !!float 3e-4
  ent_coef: auto
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.ReLU)"

# edt-gym's own keys (rl-zoo3 ignores them; see ppo.yml).
edt-gym:
  eval_freq: 100000
  eval_envs: 8
  eval_episode_steps: 1440
  checkpoint_freq: 100000
  variants:
    paper: {}
    # The hinge family along the speed-libration trade-off (hinge45: the first generation's).
    hinge30:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 30.0, hinge_weight: 20.0}
    hinge40:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 40.0, hinge_weight: 20.0}
    hinge45:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 45.0, hinge_weight: 20.0}
    hinge50:
      env_kwargs: {<<: *training-starts, reward: hinge, hinge_limit_deg: 50.0, hinge_weight: 20.0}
