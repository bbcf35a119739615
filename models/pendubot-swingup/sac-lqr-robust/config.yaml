task: pendubot-swingup
algo: sac
seed: 0
timesteps: 60000
n_envs: 1
hyperparams:
  n_timesteps: 60000.0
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
  catch:
    q_velocity: 0.1
    r: 16.0
  policy_kwargs:
    net_arch:
    - 128
    - 128
    activation_fn: relu
  frame_stack: 1
eval:
  freq: 5000
  episodes: 1
worlds:
  kind: suite
  pool: 256
  seed: 0
  ends: 0.0
  nominal_share: 0.25
command: python scripts/train_baseline.py --task pendubot-swingup --algo sac --seed
  0 --timesteps 60000 --n-envs 1 --eval-freq 5000 --worlds suite --validate-every
  6000 --catch --eval-episodes 1
versions:
  python: 3.11.7
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
  gymnasium: 1.4.0
  numpy: 2.4.6
status: finished
controller: sac-lqr
catch:
  rho: 10.0
  release: 3.0
  q_angle: 1.0
  q_velocity: 0.1
  r: 16.0
random_starts: 0.0
simulated_periods: 1924340
cpu_seconds: 548.2
validation:
  chosen: 54000
  periods: 5219538
  cpu_seconds: 10.8
wall_seconds: 762.7
model: best_model.zip
evaluation:
  mean_return: 88.54446237648779
  std_return: 0.0
  success_rate: 1.0
  seeds:
  - 20000
published_from: runs/models/pendubot-swingup/sac-lqr/0
