task: pendubot-balance
algo: ppo
seed: 0
timesteps: 4000000
n_envs: 64
hyperparams:
  n_timesteps: 4000000.0
  frame_skip: 1
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  features: trig
  n_steps: 256
  batch_size: 4096
  n_epochs: 10
  gamma: 0.998
  gae_lambda: 0.95
  learning_rate: 0.0001
  clip_range: 0.1
  ent_coef: 0.0
  action_rate: 10
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -2.0
  frame_stack: 1
eval:
  freq: 400000
  episodes: 5
worlds:
  kind: suite
  pool: 256
  seed: 0
  ends: 0.5
  nominal_share: 0.25
command: python scripts/train_baseline.py --task pendubot-balance --algo ppo --seed
  0 --timesteps 4000000 --n-envs 64 --worlds suite --world-ends 0.5 --validate-every
  200000
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
simulated_periods: 4014080
cpu_seconds: 212.7
validation:
  chosen: 3800000
  periods: 3443014
  cpu_seconds: 33.0
wall_seconds: 399.4
model: best_model.zip
evaluation:
  mean_return: 59.871789834401724
  std_return: 0.22520730768489966
  success_rate: 1.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/pendubot-balance/ppo/0
