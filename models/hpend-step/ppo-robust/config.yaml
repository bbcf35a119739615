task: hpend-step
algo: ppo
seed: 0
timesteps: 1000000
n_envs: 64
hyperparams:
  n_timesteps: 1000000.0
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  features: raw
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  action_rate: 10
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -1.0
  frame_skip: 1
  frame_stack: 1
eval:
  freq: 100000
  episodes: 5
worlds:
  kind: suite
  pool: 256
  seed: 0
  ends: 0.0
  nominal_share: 0.25
command: python scripts/train_baseline.py --task hpend-step --algo ppo --seed 0 --timesteps
  1000000 --n-envs 64 --worlds suite
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
simulated_periods: 1003520
cpu_seconds: 74.6
validation:
  chosen: 900032
  periods: 436073
  cpu_seconds: 3.0
wall_seconds: 117.4
model: best_model.zip
evaluation:
  mean_return: 11.420638788485764
  std_return: 0.0
  success_rate: 1.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/hpend-step/ppo/0
