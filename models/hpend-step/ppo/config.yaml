task: hpend-step
algo: ppo
seed: 0
timesteps: 200000
n_envs: 8
hyperparams:
  n_timesteps: 200000.0
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  features: raw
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
    log_std_init: -1.0
  frame_skip: 1
eval:
  freq: 20000
  episodes: 5
command: python scripts/train_baseline.py --task hpend-step --algo ppo --seed 0 --timesteps
  200000 --n-envs 8
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
wall_seconds: 67.6
model: best_model.zip
evaluation:
  mean_return: 11.92126663850948
  std_return: 0.0
  success_rate: 1.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/hpend-step/ppo/0
