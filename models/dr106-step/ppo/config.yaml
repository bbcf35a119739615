task: dr106-step
algo: ppo
seed: 0
timesteps: 900000
n_envs: 64
hyperparams:
  n_timesteps: 900000.0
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
  learning_rate: 0.001
  clip_range: 0.2
  ent_coef: 0.001
  policy_kwargs:
    net_arch:
    - 128
    - 128
    activation_fn: tanh
    log_std_init: -0.5
eval:
  freq: 90000
  episodes: 5
command: python scripts/train_baseline.py --task dr106-step --algo ppo --seed 0 --timesteps
  900000 --n-envs 64
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
wall_seconds: 64.9
model: best_model.zip
evaluation:
  mean_return: 8.583630612910603
  std_return: 0.0
  success_rate: 1.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/dr106-step/ppo/0
