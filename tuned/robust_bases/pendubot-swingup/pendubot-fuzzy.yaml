task: pendubot-swingup
controller: pendubot-fuzzy
note: The pump of the swing-up's first robust stage (the eight swing-up numbers of
  cvar, trial 475 of pendubot-swingup/pendubot-fuzzy/swingup/s.t. swingup_time<=3/robust48-cvar-suite),
  the base of its second stage, which searches the balancing law and the catch (tuned/robust_plan.yaml).
command: python scripts/tune.py --task pendubot-swingup --controller pendubot-fuzzy
  --robust 48 --worlds suite --aggregate cvar --failure-cost 100 --constraint 'swingup_time<=3'
  --batch 25 --trials 1500 --storage runs/robust.db --out runs/robust-cvar --no-plots
params:
  k1: 0.3846249225656795
  k2: 0.1583913108892408
  k3: 0.054326095294054196
  k4: 0.3044489588230476
  mu1: 0.7458053800530263
  mu2: 0.6425786061312694
  lam: 0.93582748040129
  G: 65.53072298871339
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
making_cost:
  simulated_periods: 258823014
  cpu_seconds: 288.7
  search:
    simulated_periods: 238349800
    cpu_seconds: 263.3
  choice:
    simulated_periods: 20473214
    cpu_seconds: 25.4
  studies:
  - study: pendubot-swingup/pendubot-fuzzy/swingup/s.t. swingup_time<=3/robust48-mean-suite
    trials: 1500
    simulated_periods: 117588781
    cpu_seconds: 131.5
  - study: pendubot-swingup/pendubot-fuzzy/swingup/s.t. swingup_time<=3/robust48-cvar-suite
    trials: 1500
    simulated_periods: 120761019
    cpu_seconds: 131.8
  choices:
  - chose: 'pendubot-swingup/pendubot-fuzzy: cvar, trial 475'
    validated_sets: 35
    simulated_periods: 20473214
    cpu_seconds: 25.4
  reproduced: true
  check: the re-run chose cvar, trial 475, its parameters within 1.4e-16 relative
    of the shipped
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own; its reproduction check and choice again on 05a157e, the studies resumed'
