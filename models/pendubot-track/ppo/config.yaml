task: pendubot-track
algo: ppo
seed: 0
timesteps: 2000000
n_envs: 8
hyperparams:
  n_timesteps: 2000000.0
  frame_skip: 4
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  features: trig
  n_steps: 256
  batch_size: 256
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
    log_std_init: -2.0
  frame_stack: 1
eval:
  freq: 200000
  episodes: 5
worlds:
  kind: nominal
  pool: 256
  seed: 0
  ends: 0.0
  nominal_share: 0.25
command: python scripts/train_baseline.py --task pendubot-track --algo ppo --seed
  0 --timesteps 2000000 --n-envs 8 --validate-every 200000
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
simulated_periods: 7979750
cpu_seconds: 391.5
validation:
  chosen: 1600000
  periods: 1934283
  cpu_seconds: 6.7
wall_seconds: 535.2
model: best_model.zip
evaluation:
  mean_return: 9.710094270173805
  std_return: 0.0
  success_rate: 1.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/pendubot-track/ppo/0
