worlds:
  drawn_suite: realaigym-pendubot
  n: 256
  seed: 7
  ends: 0.0
nominal_seeds:
- 0
- 1
- 2
- 3
- 4
controller: sac-lqr
checkpoints:
- steps: 6000
  periods: 1305000
  headline: .nan
  success: 0.0
  robustness: 0.44140625
  categories:
    actuator: 0.4375
    delay: 0.65625
    disturbance: 0.65625
    encoder: 0.5
    initial_state: 0.21875
    mismatch: 0.25
    noise: 0.28125
    torque_noise: 0.53125
  training_periods: 30100
  cpu_seconds: 33.76
- steps: 12000
  periods: 1305000
  headline: 7.423999999999404
  success: 1.0
  robustness: 0.4609375
  categories:
    actuator: 0.3125
    delay: 0.21875
    disturbance: 0.40625
    encoder: 0.5625
    initial_state: 0.5
    mismatch: 0.59375
    noise: 0.96875
    torque_noise: 0.125
  training_periods: 62513
  cpu_seconds: 78.28
- steps: 18000
  periods: 1305000
  headline: 8.98399999999967
  success: 1.0
  robustness: 0.265625
  categories:
    actuator: 0.1875
    delay: 0.375
    disturbance: 0.0
    encoder: 0.625
    initial_state: 0.25
    mismatch: 0.46875
    noise: 0.1875
    torque_noise: 0.03125
  training_periods: 120535
  cpu_seconds: 133.61
- steps: 24000
  periods: 1305000
  headline: 3.7439999999998093
  success: 1.0
  robustness: 0.9453125
  categories:
    actuator: 1.0
    delay: 0.8125
    disturbance: 1.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 0.78125
    noise: 0.96875
    torque_noise: 1.0
  training_periods: 161252
  cpu_seconds: 190.2
- steps: 30000
  periods: 1305000
  headline: .nan
  success: 0.0
  robustness: 0.0
  categories:
    actuator: 0.0
    delay: 0.0
    disturbance: 0.0
    encoder: 0.0
    initial_state: 0.0
    mismatch: 0.0
    noise: 0.0
    torque_noise: 0.0
  training_periods: 202585
  cpu_seconds: 258.24
- steps: 36000
  periods: 1305000
  headline: .nan
  success: 0.0
  robustness: 0.85546875
  categories:
    actuator: 1.0
    delay: 0.8125
    disturbance: 1.0
    encoder: 0.75
    initial_state: 0.9375
    mismatch: 0.53125
    noise: 0.8125
    torque_noise: 1.0
  training_periods: 245595
  cpu_seconds: 308.1
- steps: 42000
  periods: 1305000
  headline: 3.8359999999997987
  success: 1.0
  robustness: 0.984375
  categories:
    actuator: 1.0
    delay: 1.0
    disturbance: 1.0
    encoder: 1.0
    initial_state: 0.96875
    mismatch: 0.9375
    noise: 0.96875
    torque_noise: 1.0
  training_periods: 290117
  cpu_seconds: 358.08
- steps: 48000
  periods: 1305000
  headline: .nan
  success: 0.0
  robustness: 0.57421875
  categories:
    actuator: 1.0
    delay: 0.5625
    disturbance: 0.0
    encoder: 0.65625
    initial_state: 0.5625
    mismatch: 0.34375
    noise: 0.53125
    torque_noise: 0.9375
  training_periods: 354495
  cpu_seconds: 402.1
- steps: 54000
  periods: 1305000
  headline: .nan
  success: 0.0
  robustness: 0.0390625
  categories:
    actuator: 0.0
    delay: 0.0
    disturbance: 0.0
    encoder: 0.0
    initial_state: 0.3125
    mismatch: 0.0
    noise: 0.0
    torque_noise: 0.0
  training_periods: 404115
  cpu_seconds: 464.49
- steps: 60000
  periods: 1305000
  headline: .nan
  success: 0.0
  robustness: 0.12109375
  categories:
    actuator: 0.0
    delay: 0.0
    disturbance: 0.0
    encoder: 0.1875
    initial_state: 0.6875
    mismatch: 0.03125
    noise: 0.0625
    torque_noise: 0.0
  training_periods: 484800
  cpu_seconds: 532.98
