# TD3 hyperparameters per task (rl-baselines3-zoo layout, see ppo.yml for the non-SB3 keys).
# noise_type (normal or ornstein-uhlenbeck) and noise_std set the exploration noise, as in the zoo.
default:
  n_timesteps: !!float 2e4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  features: raw
  noise_type: normal
  noise_std: 0.1
  learning_rate: !!float 1e-3
  buffer_size: 100000
  learning_starts: 1000
  batch_size: 256
  gamma: 0.98
  train_freq: 8
  gradient_steps: 8
  policy_kwargs:
    net_arch: [64, 64]
    activation_fn: relu
