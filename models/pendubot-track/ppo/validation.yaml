worlds:
  drawn_suite: pendubot-track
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
  periods: 54197
  headline: 15.090723453116905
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
  training_periods: 791403
  cpu_seconds: 38.52
- steps: 400000
  periods: 67654
  headline: 13.851615385942605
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
  training_periods: 1586927
  cpu_seconds: 73.48
- steps: 600000
  periods: 74955
  headline: 11.451579605078674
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
  training_periods: 2383666
  cpu_seconds: 102.38
- steps: 800000
  periods: 72688
  headline: 7.153149187432217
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
  training_periods: 3180693
  cpu_seconds: 135.93
- steps: 1000000
  periods: 88576
  headline: 24.471297618183225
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
  training_periods: 3978090
  cpu_seconds: 189.81
- steps: 1200000
  periods: 109446
  headline: 22.776962979244836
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
  training_periods: 4776210
  cpu_seconds: 231.05
- steps: 1400000
  periods: 307103
  headline: 0.04302910681228939
  success: 1.0
  robustness: 0.3359375
  categories:
    actuator: 0.5
    delay: 0.0625
    disturbance: 0.0
    encoder: 0.3125
    initial_state: 0.90625
    mismatch: 0.46875
    noise: 0.4375
    torque_noise: 0.0
  training_periods: 5576166
  cpu_seconds: 271.73
- steps: 1600000
  periods: 297415
  headline: 0.03147150471313828
  success: 1.0
  robustness: 0.44140625
  categories:
    actuator: 0.6875
    delay: 0.15625
    disturbance: 0.0
    encoder: 0.3125
    initial_state: 0.6875
    mismatch: 0.90625
    noise: 0.71875
    torque_noise: 0.0625
  training_periods: 6376166
  cpu_seconds: 308.8
- steps: 1800000
  periods: 285999
  headline: 0.04389105662869991
  success: 1.0
  robustness: 0.421875
  categories:
    actuator: 0.625
    delay: 0.15625
    disturbance: 0.0
    encoder: 0.3125
    initial_state: 0.78125
    mismatch: 0.78125
    noise: 0.71875
    torque_noise: 0.0
  training_periods: 7176166
  cpu_seconds: 358.68
- steps: 2000000
  periods: 301105
  headline: 0.02920277820226655
  success: 1.0
  robustness: 0.43359375
  categories:
    actuator: 0.46875
    delay: 0.0625
    disturbance: 0.0
    encoder: 0.34375
    initial_state: 1.0
    mismatch: 0.875
    noise: 0.71875
    torque_noise: 0.0
  training_periods: 7976166
  cpu_seconds: 392.0
- steps: 2000896
  periods: 275145
  headline: 0.031848449764189504
  success: 1.0
  robustness: 0.3984375
  categories:
    actuator: 0.25
    delay: 0.0625
    disturbance: 0.0
    encoder: 0.28125
    initial_state: 1.0
    mismatch: 0.875
    noise: 0.71875
    torque_noise: 0.0
  training_periods: 7979750
  cpu_seconds: 392.33
