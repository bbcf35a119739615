task: pendubot-balance
controller: pendubot-fuzzy
study: pendubot-balance/pendubot-fuzzy/ise
objectives:
- ise
cost:
- 0.004678832377736544
paper_cost:
- 0.004678832377736544
trials: 40
trial_seconds: 10.0
params:
  k1: 1.0
  k2: 0.167
  k3: 1.0
  k4: 0.1
  mu1: 0.5
  mu2: 0.5
  lam: 0.7
  G: 33.0
  kp1: 0.88
  kd1: 4.25
  kp2: 21.65
  kd2: 2.75
  lambda_b: 0.75
  catch_q1: 0.1
  catch_q2: 0.2
  catch_torque: 6.0
  dither_amplitude: 0.0
  dither_frequency: 20.0
  dither_offset: 0.0
  dither_band: 0.2
command: python scripts/tune.py --task pendubot-balance --controller pendubot-fuzzy
  --trials 40
