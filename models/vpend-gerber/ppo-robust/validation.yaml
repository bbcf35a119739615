worlds:
  drawn_suite: vpend-gerber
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
  periods: 261000
  headline: 0.1688199394046888
  success: 1.0
  robustness: 0.61328125
  categories:
    actuator: 1.0
    delay: 0.40625
    disturbance: 0.0
    encoder: 0.625
    initial_state: 1.0
    mismatch: 0.53125
    noise: 0.75
    torque_noise: 0.59375
  training_periods: 1000000
  cpu_seconds: 102.23
- steps: 400000
  periods: 261000
  headline: 0.16166001497176447
  success: 1.0
  robustness: 0.5703125
  categories:
    actuator: 1.0
    delay: 0.3125
    disturbance: 0.0
    encoder: 0.375
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.625
    torque_noise: 0.59375
  training_periods: 1400000
  cpu_seconds: 111.81
- steps: 600000
  periods: 261000
  headline: 0.0941807349634536
  success: 1.0
  robustness: 0.57421875
  categories:
    actuator: 1.0
    delay: 0.3125
    disturbance: 0.03125
    encoder: 0.40625
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.59375
    torque_noise: 0.59375
  training_periods: 1800000
  cpu_seconds: 122.64
- steps: 800000
  periods: 261000
  headline: 0.10158495144501327
  success: 1.0
  robustness: 0.578125
  categories:
    actuator: 1.0
    delay: 0.3125
    disturbance: 0.15625
    encoder: 0.34375
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.59375
  training_periods: 2200000
  cpu_seconds: 134.1
- steps: 1000000
  periods: 261000
  headline: 0.17357060235913366
  success: 1.0
  robustness: 0.53515625
  categories:
    actuator: 1.0
    delay: 0.09375
    disturbance: 0.21875
    encoder: 0.15625
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.59375
  training_periods: 2600000
  cpu_seconds: 146.62
- steps: 1200000
  periods: 261000
  headline: 0.1127328253228663
  success: 1.0
  robustness: 0.5390625
  categories:
    actuator: 1.0
    delay: 0.09375
    disturbance: 0.21875
    encoder: 0.1875
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.59375
  training_periods: 3000000
  cpu_seconds: 158.24
- steps: 1400000
  periods: 261000
  headline: 0.17973882149289191
  success: 1.0
  robustness: 0.5234375
  categories:
    actuator: 1.0
    delay: 0.09375
    disturbance: 0.21875
    encoder: 0.0625
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.59375
  training_periods: 3400000
  cpu_seconds: 169.23
- steps: 1600000
  periods: 261000
  headline: 0.12001108672713563
  success: 1.0
  robustness: 0.53515625
  categories:
    actuator: 1.0
    delay: 0.09375
    disturbance: 0.21875
    encoder: 0.15625
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.59375
  training_periods: 3800000
  cpu_seconds: 181.7
- steps: 1800000
  periods: 261000
  headline: 0.22581027306705095
  success: 1.0
  robustness: 0.52734375
  categories:
    actuator: 1.0
    delay: 0.09375
    disturbance: 0.21875
    encoder: 0.09375
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.59375
  training_periods: 4200000
  cpu_seconds: 193.36
- steps: 2000000
  periods: 261000
  headline: 0.14082864737024664
  success: 1.0
  robustness: 0.515625
  categories:
    actuator: 1.0
    delay: 0.09375
    disturbance: 0.21875
    encoder: 0.0
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.59375
  training_periods: 4600000
  cpu_seconds: 206.58
- steps: 2007040
  periods: 261000
  headline: 0.18456672956505288
  success: 1.0
  robustness: 0.52734375
  categories:
    actuator: 1.0
    delay: 0.09375
    disturbance: 0.21875
    encoder: 0.09375
    initial_state: 1.0
    mismatch: 0.65625
    noise: 0.5625
    torque_noise: 0.59375
  training_periods: 4614080
  cpu_seconds: 206.9
