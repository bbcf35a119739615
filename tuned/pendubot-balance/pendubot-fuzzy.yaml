task: pendubot-balance
controller: pendubot-fuzzy
study: pendubot-balance/pendubot-fuzzy/F100-catch-ends-mean
objectives:
- ise
source: trial 465
cost:
- 33.205852280775304
paper_cost:
- 35.231684405427906
trials: 500
trial_seconds: 94.1
simulated_periods: 41673974
cpu_seconds: 27.1
params:
  k1: 1.0
  k2: 0.167
  k3: 1.0
  k4: 0.1
  mu1: 0.5
  mu2: 0.5
  lam: 0.7
  G: 33.0
  kp1: 1.7056444180116952
  kd1: 3.536701971779205
  kp2: 23.17998950560559
  kd2: 2.076824192124918
  lambda_b: 0.7785081702719239
  catch_q1: 0.0907037488665307
  catch_q2: 0.16119953313225285
  catch_torque: 8.978559301863461
  dither_amplitude: 0.0
  dither_frequency: 20.0
  dither_offset: 0.0
  dither_band: 0.2
command: python scripts/tune.py --task pendubot-balance --controller pendubot-fuzzy
  --robust 48 --worlds suite --aggregate mean --study-name pendubot-balance/pendubot-fuzzy/F100-catch-ends-mean
  --failure-cost 100 --constraint 'ise<=0.01012' --batch 25 --trials 500 --params
  kp1,kd1,kp2,kd2,lambda_b,catch_q1,catch_q2,catch_torque --range kp1=0.3:3 --range
  kd1=1.5:12 --range kp2=7:60 --range kd2=1:8 --range lambda_b=0.5:0.95 --world-ends
  0.5 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 465
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.009790671003853819
    success: 1.0
    robustness: 0.58984375
  paper_validation:
    headline: 0.010126170128866125
    success: 1.0
    robustness: 0.57421875
  validated_sets: 20
  simulated_periods: 16734580
  cpu_seconds: 12.5
making_cost:
  simulated_periods: 102682005
  cpu_seconds: 68.7
  search:
    simulated_periods: 85947425
    cpu_seconds: 56.2
  choice:
    simulated_periods: 16734580
    cpu_seconds: 12.5
  studies:
  - study: pendubot-balance/pendubot-fuzzy/F100-catch-ends-mean
    trials: 500
    simulated_periods: 41673974
    cpu_seconds: 27.1
  - study: pendubot-balance/pendubot-fuzzy/F100-catch-ends-cvar
    trials: 500
    simulated_periods: 44273451
    cpu_seconds: 29.1
  choices:
  - chose: 'pendubot-balance/pendubot-fuzzy: mean, trial 465'
    validated_sets: 20
    simulated_periods: 16734580
    cpu_seconds: 12.5
  reproduced: true
  check: 'the re-run chose mean, trial 465, its parameters within 3.1e-16 relative
    of the shipped; the re-run repeats the shipped trials: 20500 of 20500 cells to
    the bit, every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own; its reproduction check and choice again on 05a157e, the studies resumed'
