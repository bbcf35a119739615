task: pendubot-swingup
controller: pendubot-fuzzy
study: pendubot-swingup/pendubot-fuzzy/swingup
objectives:
- swingup
cost:
- 0.9000000000000007
paper_cost:
- 17.07495096139681
trials: 150
params:
  k1: 0.32733340504550296
  k2: 0.021464829510150378
  k3: 4.261329108760856
  k4: 0.020298995780024875
  mu1: 0.5705835472124823
  mu2: 0.15042429611065425
  lam: 0.9825508760914108
  G: 19.89470460115222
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
command: make tune
trial_seconds: 36.8
