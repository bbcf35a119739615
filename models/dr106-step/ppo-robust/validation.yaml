worlds:
  drawn_suite: dr106-step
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
  periods: 258192
  headline: 1.1612239892982186
  success: 1.0
  robustness: 0.53515625
  categories:
    actuator: 0.78125
    delay: 0.0625
    disturbance: 0.5625
    encoder: 0.0
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.5625
    torque_noise: 0.3125
  training_periods: 2199996
  cpu_seconds: 89.55
- steps: 400000
  periods: 258390
  headline: 0.8587177217137129
  success: 1.0
  robustness: 0.53125
  categories:
    actuator: 0.75
    delay: 0.0625
    disturbance: 0.625
    encoder: 0.03125
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.53125
    torque_noise: 0.25
  training_periods: 2599996
  cpu_seconds: 110.6
- steps: 600000
  periods: 261000
  headline: 1.6714533074393594
  success: 1.0
  robustness: 0.5625
  categories:
    actuator: 0.90625
    delay: 0.0625
    disturbance: 0.65625
    encoder: 0.0
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.5625
    torque_noise: 0.3125
  training_periods: 2999995
  cpu_seconds: 131.67
- steps: 800000
  periods: 261000
  headline: 2.115712427832673
  success: 1.0
  robustness: 0.57421875
  categories:
    actuator: 0.90625
    delay: 0.0625
    disturbance: 0.71875
    encoder: 0.0
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.5625
    torque_noise: 0.34375
  training_periods: 3399994
  cpu_seconds: 147.9
- steps: 1000000
  periods: 261000
  headline: 3.3863358289234577
  success: 1.0
  robustness: 0.5859375
  categories:
    actuator: 0.96875
    delay: 0.0625
    disturbance: 0.78125
    encoder: 0.0
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.5625
    torque_noise: 0.3125
  training_periods: 3799994
  cpu_seconds: 165.91
- steps: 1200000
  periods: 261000
  headline: 3.845542691547616
  success: 1.0
  robustness: 0.58203125
  categories:
    actuator: 0.96875
    delay: 0.0625
    disturbance: 0.71875
    encoder: 0.03125
    initial_state: 1.0
    mismatch: 1.0
    noise: 0.625
    torque_noise: 0.25
  training_periods: 4199994
  cpu_seconds: 189.06
- steps: 1400000
  periods: 261000
  headline: 5.152124941146559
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
  training_periods: 4599994
  cpu_seconds: 209.32
- steps: 1600000
  periods: 261000
  headline: 6.546970258327116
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
  training_periods: 4999994
  cpu_seconds: 230.05
- steps: 1800000
  periods: 261000
  headline: 8.800289148946751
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
  training_periods: 5399994
  cpu_seconds: 247.93
- steps: 2000000
  periods: 261000
  headline: 10.709933634257991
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
  training_periods: 5799994
  cpu_seconds: 266.08
- steps: 2007040
  periods: 261000
  headline: 10.85047869050161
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
  training_periods: 5814074
  cpu_seconds: 267.16
