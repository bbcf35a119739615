# SAC hyperparameters per task: an rl-baselines3-zoo file, keyed by Gymnasium id (see
# ppo.yml for the keys that are not the algorithm's).
# SAC does one gradient step per environment step: about 45 steps/s on one core here, so its
# budgets are small.
default:
  n_timesteps: !!float 2e4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  learning_rate: !!float 1e-3
  buffer_size: 100000
  learning_starts: 1000
  batch_size: 256
  tau: 0.02
  gamma: 0.98
  train_freq: 8
  gradient_steps: 8
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.ReLU)"

fuzzygym/PendubotBalance-v1:
  # frame_skip 4 as for PPO: 20,000 decisions are 80,000 control periods (40 episodes).
  n_timesteps: !!float 2e4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 4}
  learning_rate: !!float 1e-3
  buffer_size: 100000
  learning_starts: 1000
  batch_size: 256
  tau: 0.02
  gamma: 0.98
  train_freq: 8
  gradient_steps: 8
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.ReLU)"

fuzzygym/DR106Step-v1:
  # frame_skip 2 as for PPO. About 100 decisions/s on one shared core (one gradient step each):
  # 140,000 decisions (280 episodes) in about 25 min. Short runs (16,000 steps) with VecNormalize
  # or 4 environments learned no faster than this plain setting; the buffer keeps every step.
  n_timesteps: !!float 1.4e5
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  env_wrapper:
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 2}
  learning_rate: !!float 1e-3
  buffer_size: 200000
  learning_starts: 1000
  batch_size: 256
  tau: 0.02
  gamma: 0.98
  train_freq: 8
  gradient_steps: 8
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.ReLU)"

fuzzygym/PendubotSwingup-v1:
  # The policy of sac-lqr (fuzzygym.baselines.catch): trained on CatchEnv, whose LQR takes over
  # in the goal's basin. frame_skip 4: a decision every 20 ms, 500 per episode.
  n_timesteps: !!float 4e4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 4}
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 2000
  batch_size: 256
  tau: 0.02
  gamma: 0.99
  train_freq: 8
  gradient_steps: 8
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.ReLU)"

fuzzygym/RealAIGymPendubot-v2:
  # As pendubot-swingup; frame_skip 5: a decision every 10 ms (RealAIGym's SAC dt), 1,000 per episode.
  n_timesteps: !!float 6e4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 5}
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 2000
  batch_size: 256
  tau: 0.02
  gamma: 0.99
  train_freq: 8
  gradient_steps: 8
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.ReLU)"

fuzzygym/RealAIGymPendubotA0-v1:
  # As realaigym-pendubot (design A.0: the v1 board's plant).
  n_timesteps: !!float 6e4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 5}
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 2000
  batch_size: 256
  tau: 0.02
  gamma: 0.99
  train_freq: 8
  gradient_steps: 8
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.ReLU)"

fuzzygym/PendubotSwingup-v1/suite:
  # The suite's worlds (--worlds suite), the catch's LQR gentler: with Q = I, R = 1 it holds no
  # encoder world (a caught swing-up's top is the LQR's), with the velocity weight 0.1 and R = 16
  # the robust policy held them all (tried: the default catch, 0.48 on the validation worlds
  # after 60,000 steps; this one 0.66 after 36,000).
  n_timesteps: !!float 6e4
  policy: MlpPolicy
  n_envs: 1
  normalize: false
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 4}
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 2000
  batch_size: 256
  tau: 0.02
  gamma: 0.99
  train_freq: 8
  gradient_steps: 8
  catch: {q_velocity: 0.1, r: 16.0}
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.ReLU)"

