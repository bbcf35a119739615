task: pendubot-balance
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
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -2.0
eval:
  freq: 200000
  episodes: 5
command: python scripts/train_baseline.py --task pendubot-balance --algo ppo --seed
  0 --timesteps 2000000 --n-envs 8
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
wall_seconds: 2306.3
model: best_model.zip
evaluation:
  mean_return: 13.28698990677072
  std_return: 1.0028416222862961
  success_rate: 0.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models-long/pendubot-balance/ppo/0
