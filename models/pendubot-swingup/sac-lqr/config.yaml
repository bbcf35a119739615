task: pendubot-swingup
algo: sac
seed: 0
timesteps: 40000
n_envs: 1
hyperparams:
  n_timesteps: 40000.0
  frame_skip: 4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  features: trig
  learning_rate: 0.001
  buffer_size: 300000
  learning_starts: 2000
  batch_size: 256
  tau: 0.02
  gamma: 0.99
  train_freq: 8
  gradient_steps: 8
  policy_kwargs:
    net_arch:
    - 128
    - 128
    activation_fn: relu
eval:
  freq: 5000
  episodes: 1
command: python -m fuzzygym.baselines.catch --task pendubot-swingup --algo sac --eval-freq
  5000 --save-dir /tmp/runs_final
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
wall_seconds: 521.7
model: best_model.zip
controller: sac-lqr
catch:
  rho: 10.0
  release: 3.0
  q_angle: 1.0
  q_velocity: 1.0
  r: 1.0
evaluation:
  mean_return: 81.99782026328859
  std_return: 0.0
  success_rate: 1.0
  seeds:
  - 20000
  - 20001
  - 20002
  - 20003
  - 20004
published_from: /tmp/runs_final/pendubot-swingup/sac-lqr/0
published_at: '2026-12-15'
