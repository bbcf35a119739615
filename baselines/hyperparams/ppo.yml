# PPO hyperparameters per task: a file of rl-baselines3-zoo's own format, one per algorithm,
# keyed by Gymnasium id; `default` applies to an id without an entry. It trains as it is with
#   python -m rl_zoo3.train --algo ppo --env fuzzygym/PendubotBalance-v1 \
#       --gym-packages fuzzygym.envs -conf baselines/hyperparams/ppo.yml
# and scripts/train_baseline.py reads the same file (fuzzygym.baselines.hyperparams). Besides the
# algorithm's arguments and the zoo's n_timesteps (the budget when --timesteps is not given),
# policy, n_envs, normalize (VecNormalize: true, false, or its arguments) and frame_stack (the
# policy sees its last k decisions' normalised inputs):
# - env_wrapper PolicyFeatures {features: trig}: wrapped angles as cos/sin pairs (without it the
#   policy sees the observation as the environment gives it, `raw`);
# - env_wrapper ActionRepeat {frame_skip: k}: the policy decides every k control periods and holds
#   its action (n_timesteps then counts decisions, each k environment steps);
# - vec_env_wrapper ActionRatePenalty {weight: w}: a training reward's penalty per second on the
#   change of action between decisions (fuzzygym.baselines.shaping).
# An entry `<id>/suite` is the one for training on the robustness suite's worlds (--worlds suite;
# the zoo never picks it); there, for a caught swing-up, catch sets the LQR switch's parameters.
default:
  n_timesteps: !!float 2e5
  policy: MlpPolicy
  n_envs: 4
  normalize: true
  n_steps: 512
  batch_size: 64
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh)"

fuzzygym/PendubotBalance-v1:
  # Near the upright a few volts of noise topple the Pendubot within half a second: start the
  # exploration small (log_std_init -2: a standard deviation of 0.14, 1.3 V). On v1 (episodes end
  # outside |e1| <= 0.8, |e2| <= 1.2) 300k steps take 1.5 min.
  n_timesteps: !!float 3e5
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 4}
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-2.0)"

fuzzygym/PendubotSwingup-v1:
  n_timesteps: !!float 5e5
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 4}
  n_steps: 1024
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  use_sde: true
  sde_sample_freq: 4
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.Tanh, log_std_init=-1.0)"

fuzzygym/PendubotTrack-v1:
  # The balance entry's settings with action_rate: without it the policy chattered (bang-bang
  # between decisions) and fell out of the region after 2.6 s on every seed; with it after 2.9 s
  # (1M decisions; the start is the same every episode). No learned policy here holds the track.
  n_timesteps: !!float 2e6
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 4}
  vec_env_wrapper:
    - fuzzygym.baselines.shaping.ActionRatePenalty: {weight: 10}
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-2.0)"

fuzzygym/RealAIGymPendubot-v2:
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 4}
  n_steps: 1024
  batch_size: 256
  gamma: 0.995
  use_sde: true
  sde_sample_freq: 4
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.Tanh, log_std_init=-1.0)"

fuzzygym/DR106Step-v1:
  # 64 batched copies (one compiled call steps them all): 900k decisions in about 1 min. With
  # lr 3e-4, gamma 0.995 and log_std_init -1.5 to -2.5 PPO settled one joint 0.6-1.3 rad short
  # (the slope 1 - (e/pi)^2 pulls weakly); lr 1e-3, gamma 0.999, a little entropy, 128x128 and
  # wider exploration (log_std_init -0.5) reach the bell. Longer (3M) it climbs to 9.58 but
  # chatters at the goal (joint 3 at 0.42 rad/s every other period): not a success.
  n_timesteps: !!float 9e5
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 2}
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.999
  gae_lambda: 0.98
  learning_rate: !!float 1e-3
  clip_range: 0.2
  ent_coef: 0.001
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.Tanh, log_std_init=-0.5)"

fuzzygym/VerticalPendulumGerber-v1:
  # A unit standard deviation of exploration is 20 N m of noise on a 20 N m actuator: start at
  # 0.37 (log_std_init -1), as on the DR-106. On v1 300k steps (2 min) settle it within 6e-5 rad.
  n_timesteps: !!float 3e5
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 2}
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-1.0)"

fuzzygym/VerticalPendulumStep-v1:
  # From hanging at rest the reward's slope (1 - (e/pi)^2) barely rises over the last 0.5 rad and
  # the bell is 0.02 rad wide: with the DR-106's settings PPO stops at 0.6 rad. A larger learning
  # rate, a longer horizon (gamma 0.999) and a little entropy find the bell after ~200k steps.
  n_timesteps: !!float 4e5
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 2}
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.999
  gae_lambda: 0.98
  learning_rate: !!float 1e-3
  clip_range: 0.2
  ent_coef: 0.001
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-1.0)"

fuzzygym/HorizontalPendulumStep-v1:
  # No gravity, 240 decisions of 0.05 s: exploration starts at 0.37 (log_std_init -1).
  n_timesteps: !!float 2e5
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-1.0)"

# --- on the robustness suite's worlds (--worlds suite): 64 batched copies, a quarter on the
# nominal plant, the others one category each (fuzzygym.baselines.worlds), checkpoints chosen on
# 256 validation worlds. Without action_rate PPO's policies chatter at the goal and lose every
# world that adds noise or lag; with it (10 per second) they settle.

fuzzygym/HorizontalPendulumStep-v1/suite:
  # 1M decisions (about 2 min): validation robustness 0.54 after 0.9M (0 before 0.8M).
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  vec_env_wrapper:
    - fuzzygym.baselines.shaping.ActionRatePenalty: {weight: 10}
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-1.0)"

fuzzygym/PendubotBalance-v1/suite:
  # A decision every control period (frame_skip 1): with the encoders' velocity (1250 counts/rev,
  # a 3-sample average) no linear feedback held the Pendubot deciding every 4 periods, and only
  # gains under a tenth of the LQR's velocity gains every 2 (a scan of LQR gains scaled on the
  # suite's encoder world); every period, position gains at 0.3-0.8 and velocity gains at 0.1-0.4
  # of the LQR's hold both. A lower learning rate and clip range keep PPO from losing what it
  # found (its validation robustness rose and fell by 0.05-0.5 between checkpoints at 3e-4).
  n_timesteps: !!float 4e6
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
  vec_env_wrapper:
    - fuzzygym.baselines.shaping.ActionRatePenalty: {weight: 10}
  n_steps: 256
  batch_size: 4096
  n_epochs: 10
  gamma: 0.998
  gae_lambda: 0.95
  learning_rate: !!float 1e-4
  clip_range: 0.1
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-2.0)"

fuzzygym/DR106Step-v1/suite:
  # Trained from the nominal policy (--init-from models/dr106-step/ppo --nominal-share 0.5, its
  # observation statistics kept; from scratch, 3M decisions on the suite's worlds gave no nominal
  # success, with or without action_rate), at a tenth of its learning rate: its validation
  # robustness rose from 0.54 to 0.59 in 1M decisions, then the policy lost the goal (1.4M on).
  n_timesteps: !!float 2e6
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 2}
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.999
  gae_lambda: 0.98
  learning_rate: !!float 1e-4
  clip_range: 0.2
  ent_coef: 0.001
  policy_kwargs: "dict(net_arch=[128, 128], activation_fn=nn.Tanh, log_std_init=-0.5)"

fuzzygym/VerticalPendulumStep-v1/suite:
  # As dr106-step/suite: from the nominal policy (--init-from models/vpend-step/ppo --nominal-share
  # 0.5) at a tenth of its learning rate (1e-3), 64 copies and minibatches of 2,048 (with
  # 16 copies and minibatches of 256, a rollout's 160 gradient steps lost the nominal goal within
  # 0.2M decisions); from scratch on the suite's worlds, 3M decisions did not reach it.
  n_timesteps: !!float 2e6
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 2}
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.999
  gae_lambda: 0.98
  learning_rate: !!float 1e-4
  clip_range: 0.2
  ent_coef: 0.001
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-1.0)"

fuzzygym/VerticalPendulumGerber-v1/suite:
  # As dr106-step/suite: from the nominal policy (--init-from models/vpend-gerber/ppo --nominal-share
  # 0.5) at a tenth of its learning rate (3e-4), 64 copies and minibatches of 2,048 (with
  # 16 copies and minibatches of 256, a rollout's 160 gradient steps lost the nominal goal within
  # 0.2M decisions); from scratch on the suite's worlds, 3M decisions did not reach it.
  n_timesteps: !!float 2e6
  policy: MlpPolicy
  n_envs: 64
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 2}
  n_steps: 128
  batch_size: 2048
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 1e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-1.0)"

fuzzygym/PendubotTrack-v1/suite:
  # As pendubot-track, on 16 copies (the suite's 8 categories beside 4 nominal copies).
  n_timesteps: !!float 2e6
  policy: MlpPolicy
  n_envs: 16
  normalize: true
  env_wrapper:
    - fuzzygym.baselines.features.PolicyFeatures: {features: trig}
    - fuzzygym.baselines.features.ActionRepeat: {frame_skip: 4}
  vec_env_wrapper:
    - fuzzygym.baselines.shaping.ActionRatePenalty: {weight: 10}
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: !!float 3e-4
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=[64, 64], activation_fn=nn.Tanh, log_std_init=-2.0)"

