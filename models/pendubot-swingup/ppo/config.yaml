task: pendubot-swingup
algo: ppo
seed: 0
timesteps: 500000
n_envs: 8
hyperparams:
  n_timesteps: 500000.0
  frame_skip: 4
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  features: trig
  n_steps: 1024
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  use_sde: true
  sde_sample_freq: 4
  policy_kwargs:
    net_arch:
    - 128
    - 128
    activation_fn: tanh
    log_std_init: -1.0
eval:
  freq: 50000
  episodes: 5
command: python scripts/train_baseline.py --task pendubot-swingup --algo ppo --seed
  0 --timesteps 500000 --n-envs 8
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
wall_seconds: 1131.2
model: best_model.zip
evaluation:
  mean_return: 3.3565803755421504
  std_return: 4.440892098500626e-16
  success_rate: 0.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: runs/models/pendubot-swingup/ppo/0
