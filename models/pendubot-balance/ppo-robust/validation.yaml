worlds:
  drawn_suite: pendubot-balance
  n: 256
  seed: 7
  ends: 0.5
nominal_seeds:
- 0
- 1
- 2
- 3
- 4
controller: ppo
checkpoints:
- steps: 200000
  periods: 38790
  headline: 10.762476767479816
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
  cpu_seconds: 11.8
- steps: 400000
  periods: 37538
  headline: 7.424787588100185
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
  cpu_seconds: 23.27
- steps: 600000
  periods: 36696
  headline: 6.703088882921099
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
  cpu_seconds: 34.64
- steps: 800000
  periods: 35895
  headline: 6.232180434656587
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
  training_periods: 800000
  cpu_seconds: 47.38
- steps: 1000000
  periods: 37234
  headline: 6.21794390024033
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
  training_periods: 1000000
  cpu_seconds: 58.24
- steps: 1200000
  periods: 37475
  headline: 6.266669549049572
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
  training_periods: 1200000
  cpu_seconds: 69.23
- steps: 1400000
  periods: 38091
  headline: 6.358576294599041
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
  training_periods: 1400000
  cpu_seconds: 79.21
- steps: 1600000
  periods: 37895
  headline: 6.3876476600812016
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
  training_periods: 1600000
  cpu_seconds: 89.15
- steps: 1800000
  periods: 39253
  headline: 6.400052947026461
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
  training_periods: 1800000
  cpu_seconds: 99.4
- steps: 2000000
  periods: 39397
  headline: 6.391203862234006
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
  training_periods: 2000000
  cpu_seconds: 110.05
- steps: 2200000
  periods: 40515
  headline: 6.374585364713018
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
  training_periods: 2200000
  cpu_seconds: 118.36
- steps: 2400000
  periods: 45039
  headline: 6.409693323838286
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
  training_periods: 2400000
  cpu_seconds: 128.28
- steps: 2600000
  periods: 51598
  headline: 6.047735673781873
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
  training_periods: 2600000
  cpu_seconds: 137.92
- steps: 2800000
  periods: 77717
  headline: 5.341170831836423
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
  training_periods: 2800000
  cpu_seconds: 149.91
- steps: 3000000
  periods: 384980
  headline: 0.019236004351128308
  success: 1.0
  robustness: 0.5078125
  categories:
    actuator: 0.5625
    delay: 0.5
    disturbance: 0.0
    encoder: 0.90625
    initial_state: 0.625
    mismatch: 1.0
    noise: 0.46875
    torque_noise: 0.0
  training_periods: 3000000
  cpu_seconds: 162.33
- steps: 3200000
  periods: 389720
  headline: 0.01622022284479246
  success: 1.0
  robustness: 0.49609375
  categories:
    actuator: 0.59375
    delay: 0.5
    disturbance: 0.0
    encoder: 0.78125
    initial_state: 0.625
    mismatch: 1.0
    noise: 0.46875
    torque_noise: 0.0
  training_periods: 3200000
  cpu_seconds: 173.14
- steps: 3400000
  periods: 403224
  headline: 0.012517872463046207
  success: 1.0
  robustness: 0.4765625
  categories:
    actuator: 0.59375
    delay: 0.46875
    disturbance: 0.0
    encoder: 0.625
    initial_state: 0.65625
    mismatch: 1.0
    noise: 0.46875
    torque_noise: 0.0
  training_periods: 3400000
  cpu_seconds: 183.51
- steps: 3600000
  periods: 414074
  headline: 0.011648396830165424
  success: 1.0
  robustness: 0.47265625
  categories:
    actuator: 0.59375
    delay: 0.46875
    disturbance: 0.0
    encoder: 0.5625
    initial_state: 0.6875
    mismatch: 1.0
    noise: 0.46875
    torque_noise: 0.0
  training_periods: 3600000
  cpu_seconds: 195.1
- steps: 3800000
  periods: 413725
  headline: 0.012783100828271082
  success: 1.0
  robustness: 0.52734375
  categories:
    actuator: 1.0
    delay: 0.46875
    disturbance: 0.0
    encoder: 0.59375
    initial_state: 0.6875
    mismatch: 1.0
    noise: 0.46875
    torque_noise: 0.0
  training_periods: 3800000
  cpu_seconds: 202.16
- steps: 4000000
  periods: 423545
  headline: 0.014829997198510034
  success: 1.0
  robustness: 0.484375
  categories:
    actuator: 0.65625
    delay: 0.46875
    disturbance: 0.0
    encoder: 0.59375
    initial_state: 0.6875
    mismatch: 1.0
    noise: 0.46875
    torque_noise: 0.0
  training_periods: 4000000
  cpu_seconds: 215.4
- steps: 4014080
  periods: 420613
  headline: 0.01613150224124215
  success: 1.0
  robustness: 0.4765625
  categories:
    actuator: 0.59375
    delay: 0.46875
    disturbance: 0.0
    encoder: 0.59375
    initial_state: 0.6875
    mismatch: 1.0
    noise: 0.46875
    torque_noise: 0.0
  training_periods: 4014080
  cpu_seconds: 216.41
