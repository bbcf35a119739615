task: dr106-step
algo: ppo
seed: 0
timesteps: 2000000
n_envs: 64
hyperparams:
  n_timesteps: 2000000.0
  frame_skip: 2
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  features: raw
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.999
  gae_lambda: 0.98
  learning_rate: 0.0001
  clip_range: 0.2
  ent_coef: 0.001
  policy_kwargs:
    net_arch:
    - 128
    - 128
    activation_fn: tanh
    log_std_init: -0.5
  frame_stack: 1
eval:
  freq: 200000
  episodes: 5
worlds:
  kind: suite
  pool: 256
  seed: 0
  ends: 0.0
  nominal_share: 0.5
command: python scripts/train_baseline.py --task dr106-step --algo ppo --seed 0 --timesteps
  2000000 --n-envs 64 --worlds suite --nominal-share 0.5 --validate-every 200000 --init-from
  models/dr106-step/ppo
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
warm_start:
  model: models/dr106-step/ppo
  simulated_periods: 1800000
  cpu_seconds: 64.9
  estimated: true
simulated_periods: 5814074
cpu_seconds: 265.5
validation:
  chosen: 1000000
  periods: 2865582
  cpu_seconds: 12.9
wall_seconds: 226.8
model: best_model.zip
evaluation:
  mean_return: 8.616030657790787
  std_return: 0.0
  success_rate: 1.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/dr106-step/ppo/0_3
