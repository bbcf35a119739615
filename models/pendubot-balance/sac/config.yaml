task: pendubot-balance
algo: sac
seed: 0
timesteps: 20000
n_envs: 1
hyperparams:
  n_timesteps: 20000.0
  frame_skip: 4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  features: trig
  learning_rate: 0.001
  buffer_size: 100000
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
  freq: 2000
  episodes: 5
command: python scripts/train_baseline.py --task pendubot-balance --algo sac --seed
  0 --timesteps 20000 --n-envs 1
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
wall_seconds: 612.7
model: best_model.zip
evaluation:
  mean_return: -29.146718817062926
  std_return: 0.01968869080366196
  success_rate: 0.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/pendubot-balance/sac/0
