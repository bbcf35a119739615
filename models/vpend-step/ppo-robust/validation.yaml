worlds:
  drawn_suite: vpend-step
  n: 256
  seed: 7
  ends: 0.0
nominal_seeds:
- 0
- 1
- 2
- 3
- 4
controller: ppo
checkpoints:
- steps: 200000
  periods: 313200
  headline: 0.12893578777524853
  success: 1.0
  robustness: 0.59765625
  categories:
    actuator: 1.0
    delay: 0.40625
    disturbance: 0.0
    encoder: 0.625
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.53125
    torque_noise: 0.5625
  training_periods: 1200000
  cpu_seconds: 206.31
- steps: 400000
  periods: 313200
  headline: 0.21667199642637117
  success: 1.0
  robustness: 0.6015625
  categories:
    actuator: 1.0
    delay: 0.40625
    disturbance: 0.0
    encoder: 0.625
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.53125
    torque_noise: 0.59375
  training_periods: 1600000
  cpu_seconds: 218.86
- steps: 600000
  periods: 313200
  headline: 0.25647717439512224
  success: 1.0
  robustness: 0.58203125
  categories:
    actuator: 1.0
    delay: 0.40625
    disturbance: 0.0
    encoder: 0.4375
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.53125
    torque_noise: 0.625
  training_periods: 2000000
  cpu_seconds: 234.97
- steps: 800000
  periods: 313200
  headline: 0.14707880342678203
  success: 1.0
  robustness: 0.59765625
  categories:
    actuator: 1.0
    delay: 0.40625
    disturbance: 0.0
    encoder: 0.59375
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.53125
    torque_noise: 0.59375
  training_periods: 2400000
  cpu_seconds: 247.76
- steps: 1000000
  periods: 313200
  headline: 0.1407931900474668
  success: 1.0
  robustness: 0.58984375
  categories:
    actuator: 1.0
    delay: 0.40625
    disturbance: 0.0
    encoder: 0.53125
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.53125
    torque_noise: 0.59375
  training_periods: 2800000
  cpu_seconds: 259.55
- steps: 1200000
  periods: 313200
  headline: 0.13473175408660232
  success: 1.0
  robustness: 0.59375
  categories:
    actuator: 1.0
    delay: 0.40625
    disturbance: 0.0
    encoder: 0.53125
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.53125
    torque_noise: 0.625
  training_periods: 3200000
  cpu_seconds: 274.37
- steps: 1400000
  periods: 313200
  headline: 0.29868320783111213
  success: 1.0
  robustness: 0.58984375
  categories:
    actuator: 1.0
    delay: 0.40625
    disturbance: 0.0
    encoder: 0.5
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.53125
    torque_noise: 0.625
  training_periods: 3600000
  cpu_seconds: 284.08
- steps: 1600000
  periods: 313200
  headline: 0.16694256498477406
  success: 1.0
  robustness: 0.58984375
  categories:
    actuator: 1.0
    delay: 0.3125
    disturbance: 0.0
    encoder: 0.53125
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.65625
  training_periods: 4000000
  cpu_seconds: 296.37
- steps: 1800000
  periods: 313200
  headline: 0.21385769324641118
  success: 1.0
  robustness: 0.58984375
  categories:
    actuator: 1.0
    delay: 0.3125
    disturbance: 0.15625
    encoder: 0.34375
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.53125
    torque_noise: 0.71875
  training_periods: 4400000
  cpu_seconds: 313.33
- steps: 2000000
  periods: 313200
  headline: 0.2827332526099168
  success: 1.0
  robustness: 0.56640625
  categories:
    actuator: 1.0
    delay: 0.3125
    disturbance: 0.09375
    encoder: 0.21875
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.6875
  training_periods: 4800000
  cpu_seconds: 325.49
- steps: 2007040
  periods: 313200
  headline: 0.41145083770247853
  success: 1.0
  robustness: 0.5859375
  categories:
    actuator: 1.0
    delay: 0.3125
    disturbance: 0.09375
    encoder: 0.34375
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.71875
  training_periods: 4814080
  cpu_seconds: 325.9
