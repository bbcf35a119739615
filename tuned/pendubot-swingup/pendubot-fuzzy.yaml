task: pendubot-swingup
controller: pendubot-fuzzy
study: pendubot-swingup/pendubot-fuzzy/catch-stage-mean
objectives:
- swingup
source: trial 484
cost:
- 53.522841181916675
paper_cost:
- 66.6926952322176
trials: 500
trial_seconds: 77.8
simulated_periods: 44076472
cpu_seconds: 31.8
params:
  k1: 0.3846249225656795
  k2: 0.1583913108892408
  k3: 0.054326095294054196
  k4: 0.3044489588230476
  mu1: 0.7458053800530263
  mu2: 0.6425786061312694
  lam: 0.93582748040129
  G: 65.53072298871339
  kp1: 2.809898044497285
  kd1: 3.4653585134098748
  kp2: 24.34640825503562
  kd2: 3.31847922985384
  lambda_b: 0.7874891221331876
  catch_q1: 0.11914505921231744
  catch_q2: 0.5917529046758814
  catch_torque: 5.2345021346290785
  dither_amplitude: 0.0
  dither_frequency: 20.0
  dither_offset: 0.0
  dither_band: 0.2
command: python scripts/tune.py --task pendubot-swingup --controller pendubot-fuzzy
  --robust 48 --worlds suite --aggregate mean --study-name pendubot-swingup/pendubot-fuzzy/catch-stage-mean
  --failure-cost 100 --constraint 'swingup_time<=3' --batch 25 --trials 500 --params
  kp1,kd1,kp2,kd2,lambda_b,catch_q1,catch_q2,catch_torque --range kp1=0.3:3 --range
  kd1=1.5:12 --range kp2=7:60 --range kd2=1:8 --range lambda_b=0.5:0.95 --base tuned/robust_bases/pendubot-swingup/pendubot-fuzzy.yaml
  --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 484
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 2.349999999999972
    success: 1.0
    robustness: 0.59765625
  paper_validation:
    headline: .nan
    success: 0.0
    robustness: 0.06640625
  validated_sets: 30
  simulated_periods: 21714525
  cpu_seconds: 17.1
making_cost:
  simulated_periods: 369462182
  cpu_seconds: 369.3
  search:
    simulated_periods: 327274443
    cpu_seconds: 326.8
  choice:
    simulated_periods: 42187739
    cpu_seconds: 42.5
  studies:
  - study: pendubot-swingup/pendubot-fuzzy/swingup/s.t. swingup_time<=3/robust48-mean-suite
    trials: 1500
    simulated_periods: 117588781
    cpu_seconds: 131.5
  - study: pendubot-swingup/pendubot-fuzzy/swingup/s.t. swingup_time<=3/robust48-cvar-suite
    trials: 1500
    simulated_periods: 120761019
    cpu_seconds: 131.8
  - study: pendubot-swingup/pendubot-fuzzy/catch-stage-mean
    trials: 500
    simulated_periods: 44076472
    cpu_seconds: 31.8
  - study: pendubot-swingup/pendubot-fuzzy/catch-stage-cvar
    trials: 500
    simulated_periods: 44848171
    cpu_seconds: 31.7
  choices:
  - chose: 'pendubot-swingup/pendubot-fuzzy: cvar, trial 475'
    validated_sets: 35
    simulated_periods: 20473214
    cpu_seconds: 25.4
  - chose: 'pendubot-swingup/pendubot-fuzzy: mean, trial 484'
    validated_sets: 30
    simulated_periods: 21714525
    cpu_seconds: 17.1
  reproduced: true
  check: 'the re-run chose cvar, trial 475, its parameters within 1.4e-16 relative
    of the shipped; the re-run chose mean, trial 484, its parameters within 1.4e-16
    relative of the shipped; the re-run repeats the shipped trials: 19500 of 19500
    cells to the bit, every state and share of successes, the values within 0.0e+00
    relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own; its reproduction check and choice again on 05a157e, the studies resumed'
