# A2C hyperparameters per task (rl-baselines3-zoo layout, see ppo.yml for the non-SB3 keys).
default:
  n_timesteps: !!float 2e5
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  features: raw
  n_steps: 8
  gamma: 0.99
  learning_rate: !!float 7e-4
  use_rms_prop: true
  policy_kwargs:
    net_arch: [64, 64]
    activation_fn: tanh
