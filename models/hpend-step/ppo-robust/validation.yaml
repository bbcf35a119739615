worlds:
  drawn_suite: hpend-step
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
- steps: 100032
  periods: 2211
  headline: 324.59848258077636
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
  training_periods: 100032
  cpu_seconds: 9.36
- steps: 200000
  periods: 2671
  headline: 305.55269451305503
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
  training_periods: 200000
  cpu_seconds: 16.6
- steps: 300032
  periods: 3911
  headline: 314.17906660641546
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
  training_periods: 300032
  cpu_seconds: 25.97
- steps: 400000
  periods: 10526
  headline: 226.0251035121436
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
  training_periods: 400000
  cpu_seconds: 32.15
- steps: 500032
  periods: 58701
  headline: 12.088067254107441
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
  training_periods: 500032
  cpu_seconds: 39.04
- steps: 600000
  periods: 59577
  headline: 8.675130879004351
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
  training_periods: 600000
  cpu_seconds: 46.18
- steps: 700032
  periods: 59482
  headline: 1.7855145818370506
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
  training_periods: 700032
  cpu_seconds: 52.87
- steps: 800000
  periods: 59821
  headline: 1.0309595577322759
  success: 1.0
  robustness: 0.5234375
  categories:
    actuator: 0.75
    delay: 0.125
    disturbance: 0.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 0.625
    noise: 0.6875
    torque_noise: 0.0
  training_periods: 800000
  cpu_seconds: 59.38
- steps: 900032
  periods: 59896
  headline: 0.2631222235579116
  success: 1.0
  robustness: 0.53515625
  categories:
    actuator: 0.75
    delay: 0.125
    disturbance: 0.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 0.625
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 900032
  cpu_seconds: 65.84
- steps: 1000000
  periods: 59644
  headline: 0.5496834436322388
  success: 1.0
  robustness: 0.53515625
  categories:
    actuator: 0.75
    delay: 0.125
    disturbance: 0.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 0.625
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 1000000
  cpu_seconds: 74.72
- steps: 1003520
  periods: 59633
  headline: 0.3897383052926306
  success: 1.0
  robustness: 0.53515625
  categories:
    actuator: 0.75
    delay: 0.125
    disturbance: 0.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 0.625
    noise: 0.78125
    torque_noise: 0.0
  training_periods: 1003520
  cpu_seconds: 74.98
