worlds:
  drawn_suite: pendubot-swingup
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
  periods: 522000
  headline: 2.9799999999999587
  success: 1.0
  robustness: 0.43359375
  categories:
    actuator: 0.75
    delay: 0.1875
    disturbance: 0.0
    encoder: 0.625
    initial_state: 0.6875
    mismatch: 0.6875
    noise: 0.53125
    torque_noise: 0.0
  training_periods: 35780
  cpu_seconds: 33.62
- steps: 12000
  periods: 522000
  headline: 1.0849999999999989
  success: 1.0
  robustness: 0.6328125
  categories:
    actuator: 0.8125
    delay: 0.5625
    disturbance: 0.0
    encoder: 0.96875
    initial_state: 1.0
    mismatch: 0.9375
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 132133
  cpu_seconds: 89.52
- steps: 18000
  periods: 522000
  headline: 1.1499999999999975
  success: 1.0
  robustness: 0.62109375
  categories:
    actuator: 0.90625
    delay: 0.34375
    disturbance: 0.0
    encoder: 0.9375
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 290370
  cpu_seconds: 152.19
- steps: 24000
  periods: 522000
  headline: 1.0250000000000001
  success: 1.0
  robustness: 0.56640625
  categories:
    actuator: 0.90625
    delay: 0.125
    disturbance: 0.0
    encoder: 0.75
    initial_state: 1.0
    mismatch: 0.96875
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 555712
  cpu_seconds: 225.12
- steps: 30000
  periods: 522000
  headline: 0.8200000000000006
  success: 1.0
  robustness: 0.6484375
  categories:
    actuator: 0.90625
    delay: 0.5625
    disturbance: 0.0
    encoder: 0.9375
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 693670
  cpu_seconds: 281.92
- steps: 36000
  periods: 522000
  headline: 1.0399999999999998
  success: 1.0
  robustness: 0.66015625
  categories:
    actuator: 1.0
    delay: 0.5625
    disturbance: 0.0
    encoder: 0.9375
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 977955
  cpu_seconds: 343.0
- steps: 42000
  periods: 521538
  headline: 0.8700000000000007
  success: 1.0
  robustness: 0.61328125
  categories:
    actuator: 0.9375
    delay: 0.28125
    disturbance: 0.0
    encoder: 0.90625
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 1167992
  cpu_seconds: 396.03
- steps: 48000
  periods: 522000
  headline: 1.1099999999999983
  success: 1.0
  robustness: 0.65234375
  categories:
    actuator: 1.0
    delay: 0.5625
    disturbance: 0.0
    encoder: 0.90625
    initial_state: 1.0
    mismatch: 0.96875
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 1493975
  cpu_seconds: 442.87
- steps: 54000
  periods: 522000
  headline: 1.0949999999999986
  success: 1.0
  robustness: 0.6640625
  categories:
    actuator: 1.0
    delay: 0.5625
    disturbance: 0.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 0.96875
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 1673860
  cpu_seconds: 498.95
- steps: 60000
  periods: 522000
  headline: 1.03
  success: 1.0
  robustness: 0.6484375
  categories:
    actuator: 1.0
    delay: 0.5
    disturbance: 0.0
    encoder: 0.96875
    initial_state: 1.0
    mismatch: 0.9375
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 1924340
  cpu_seconds: 548.94
