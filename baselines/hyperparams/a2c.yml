# A2C hyperparameters per task: an rl-baselines3-zoo file, keyed by Gymnasium id (see
# ppo.yml for the keys that are not the algorithm's).
default:
  n_timesteps: !!float 2e5
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  n_steps: 8
  gamma: 0.99
  learning_rate: !!float 7e-4
  use_rms_prop: true
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh)"
