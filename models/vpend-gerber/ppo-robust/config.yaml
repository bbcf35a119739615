task: vpend-gerber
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
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0001
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -1.0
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
command: python scripts/train_baseline.py --task vpend-gerber --algo ppo --seed 0
  --timesteps 2000000 --n-envs 64 --worlds suite --nominal-share 0.5 --validate-every
  200000 --init-from models/vpend-gerber/ppo
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
warm_start:
  model: models/vpend-gerber/ppo
  simulated_periods: 600000
  cpu_seconds: 93.1
  estimated: true
simulated_periods: 4614080
cpu_seconds: 205.7
validation:
  chosen: 200000
  periods: 2871000
  cpu_seconds: 10.1
wall_seconds: 157.3
model: best_model.zip
evaluation:
  mean_return: 9.410648498819477
  std_return: 0.0
  success_rate: 1.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/vpend-gerber/ppo/0_3
