worlds:
  drawn_suite: realaigym-pendubot-a0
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
  training_periods: 30000
  cpu_seconds: 48.2
- steps: 12000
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
  training_periods: 60000
  cpu_seconds: 114.64
- steps: 18000
  periods: 1305000
  headline: .nan
  success: 0.0
  robustness: 0.02734375
  categories:
    actuator: 0.0
    delay: 0.0
    disturbance: 0.0
    encoder: 0.0625
    initial_state: 0.125
    mismatch: 0.03125
    noise: 0.0
    torque_noise: 0.0
  training_periods: 94995
  cpu_seconds: 178.98
- steps: 24000
  periods: 1305000
  headline: 3.2719999999998612
  success: 1.0
  robustness: 0.9921875
  categories:
    actuator: 1.0
    delay: 1.0
    disturbance: 1.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 0.9375
    noise: 1.0
    torque_noise: 1.0
  training_periods: 129107
  cpu_seconds: 246.28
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
  training_periods: 165537
  cpu_seconds: 302.87
- steps: 36000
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
  training_periods: 198536
  cpu_seconds: 350.24
- steps: 42000
  periods: 1305000
  headline: 2.5819999999999372
  success: 1.0
  robustness: 1.0
  categories:
    actuator: 1.0
    delay: 1.0
    disturbance: 1.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 1.0
    noise: 1.0
    torque_noise: 1.0
  training_periods: 315062
  cpu_seconds: 413.1
- steps: 48000
  periods: 1305000
  headline: 0.6920000000000005
  success: 1.0
  robustness: 0.99609375
  categories:
    actuator: 1.0
    delay: 1.0
    disturbance: 1.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 0.96875
    noise: 1.0
    torque_noise: 1.0
  training_periods: 624617
  cpu_seconds: 478.85
- steps: 54000
  periods: 1305000
  headline: 1.1980000000000008
  success: 1.0
  robustness: 1.0
  categories:
    actuator: 1.0
    delay: 1.0
    disturbance: 1.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 1.0
    noise: 1.0
    torque_noise: 1.0
  training_periods: 949477
  cpu_seconds: 544.79
- steps: 60000
  periods: 1305000
  headline: 1.378000000000001
  success: 1.0
  robustness: 1.0
  categories:
    actuator: 1.0
    delay: 1.0
    disturbance: 1.0
    encoder: 1.0
    initial_state: 1.0
    mismatch: 1.0
    noise: 1.0
    torque_noise: 1.0
  training_periods: 1279702
  cpu_seconds: 617.7
