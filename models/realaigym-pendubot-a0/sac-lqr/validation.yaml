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
  periods: 1292005
  headline: .nan
  success: 0.0
  robustness: 0.1171875
  categories:
    actuator: 0.03125
    delay: 0.0
    disturbance: 0.0
    encoder: 0.125
    initial_state: 0.5625
    mismatch: 0.21875
    noise: 0.0
    torque_noise: 0.0
  training_periods: 32400
  cpu_seconds: 36.44
- steps: 12000
  periods: 1305000
  headline: 4.683999999999706
  success: 1.0
  robustness: 0.76953125
  categories:
    actuator: 0.28125
    delay: 0.65625
    disturbance: 0.90625
    encoder: 0.625
    initial_state: 1.0
    mismatch: 0.78125
    noise: 0.90625
    torque_noise: 1.0
  training_periods: 91500
  cpu_seconds: 84.05
- steps: 18000
  periods: 1305000
  headline: 6.517999999999505
  success: 1.0
  robustness: 0.64453125
  categories:
    actuator: 0.78125
    delay: 0.6875
    disturbance: 0.65625
    encoder: 0.65625
    initial_state: 0.78125
    mismatch: 0.6875
    noise: 0.6875
    torque_noise: 0.21875
  training_periods: 142625
  cpu_seconds: 152.73
- steps: 24000
  periods: 1305000
  headline: .nan
  success: 0.0
  robustness: 0.0234375
  categories:
    actuator: 0.0
    delay: 0.0
    disturbance: 0.0
    encoder: 0.0
    initial_state: 0.0
    mismatch: 0.0
    noise: 0.1875
    torque_noise: 0.0
  training_periods: 210150
  cpu_seconds: 240.56
- steps: 30000
  periods: 1305000
  headline: 0.8760000000000007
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
  training_periods: 445050
  cpu_seconds: 308.38
- steps: 36000
  periods: 1305000
  headline: 0.9340000000000007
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
  training_periods: 810050
  cpu_seconds: 367.24
- steps: 42000
  periods: 1305000
  headline: 0.7900000000000006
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
  training_periods: 1130035
  cpu_seconds: 443.51
- steps: 48000
  periods: 1305000
  headline: 0.9140000000000008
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
  training_periods: 1475515
  cpu_seconds: 506.39
- steps: 54000
  periods: 1305000
  headline: 0.8920000000000007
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
  training_periods: 1940490
  cpu_seconds: 574.56
- steps: 60000
  periods: 1305000
  headline: 0.7740000000000006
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
  training_periods: 2405220
  cpu_seconds: 644.43
