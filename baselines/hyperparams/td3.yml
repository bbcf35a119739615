# TD3 hyperparameters per task: an rl-baselines3-zoo file, keyed by Gymnasium id (see
# ppo.yml for the keys that are not the algorithm's).
# noise_type (normal or ornstein-uhlenbeck) and noise_std set the exploration noise, as in the zoo.
default:
  n_timesteps: !!float 2e4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  noise_type: normal
  noise_std: 0.1
  learning_rate: !!float 1e-3
  buffer_size: 100000
  learning_starts: 1000
  batch_size: 256
  gamma: 0.98
  train_freq: 8
  gradient_steps: 8
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.ReLU)"
