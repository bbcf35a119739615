task: dr106-step
algo: sac
seed: 0
timesteps: 140000
n_envs: 1
hyperparams:
  n_timesteps: 140000.0
  frame_skip: 2
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  features: raw
  learning_rate: 0.001
  buffer_size: 200000
  learning_starts: 1000
  batch_size: 256
  tau: 0.02
  gamma: 0.98
  train_freq: 8
  gradient_steps: 8
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: relu
eval:
  freq: 14000
  episodes: 5
command: python scripts/train_baseline.py --task dr106-step --algo sac --seed 0 --timesteps
  140000 --n-envs 1
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
wall_seconds: 1102.6
model: best_model.zip
evaluation:
  mean_return: 8.026601667110562
  std_return: 0.0
  success_rate: 0.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/dr106-step/sac/0
