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
  periods: 50074
  headline: 18.389427867377726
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
  training_periods: 789439
  cpu_seconds: 33.07
- steps: 400000
  periods: 47761
  headline: 14.406484356239925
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
  training_periods: 1583098
  cpu_seconds: 62.57
- steps: 600000
  periods: 54816
  headline: 16.70958824346873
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
  training_periods: 2377300
  cpu_seconds: 91.22
- steps: 800000
  periods: 66454
  headline: 13.336719701200849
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
  training_periods: 3172197
  cpu_seconds: 117.79
- steps: 1000000
  periods: 81301
  headline: 8.874582587116311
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
  training_periods: 3967938
  cpu_seconds: 143.28
- steps: 1200000
  periods: 89536
  headline: 8.88695419596256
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
  training_periods: 4764238
  cpu_seconds: 173.72
- steps: 1400000
  periods: 92293
  headline: 10.491740089071108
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
  training_periods: 5560866
  cpu_seconds: 211.93
- steps: 1600000
  periods: 100600
  headline: 14.07517974178312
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
  training_periods: 6357694
  cpu_seconds: 247.51
- steps: 1800000
  periods: 359851
  headline: 0.08930375067315562
  success: 0.0
  robustness: 0.046875
  categories:
    actuator: 0.0
    delay: 0.0
    disturbance: 0.0
    encoder: 0.0
    initial_state: 0.0
    mismatch: 0.375
    noise: 0.0
    torque_noise: 0.0
  training_periods: 7155951
  cpu_seconds: 289.32
- steps: 2000000
  periods: 345659
  headline: 0.0551358599820474
  success: 1.0
  robustness: 0.3515625
  categories:
    actuator: 0.96875
    delay: 0.4375
    disturbance: 0.0
    encoder: 0.21875
    initial_state: 0.40625
    mismatch: 0.34375
    noise: 0.4375
    torque_noise: 0.0
  training_periods: 7955281
  cpu_seconds: 313.4
- steps: 2002944
  periods: 338900
  headline: 0.18040651492032705
  success: 0.0
  robustness: 0.08203125
  categories:
    actuator: 0.1875
    delay: 0.125
    disturbance: 0.0
    encoder: 0.3125
    initial_state: 0.0
    mismatch: 0.03125
    noise: 0.0
    torque_noise: 0.0
  training_periods: 7967049
  cpu_seconds: 313.76
