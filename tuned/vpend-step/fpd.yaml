task: vpend-step
controller: fpd
study: vpend-step/fpd/itae/s.t. itae<=40.97/robust48-mean-suite
objectives:
- itae
source: trial 477
cost:
- 4104.398772260845
paper_cost:
- 4141.3427334207445
trials: 500
trial_seconds: 66.1
simulated_periods: 24296160
cpu_seconds: 11.4
params:
  Emax: 5.115070686692184
  CEAmax: 62.89974313734414
  Tmax: 19.54854077858236
  mf_width: 2.0858825630121904
command: python scripts/tune.py --task vpend-step --controller fpd --robust 48 --worlds
  suite --aggregate mean --failure-cost 4101 --constraint 'itae<=40.97' --batch 25
  --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 477
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 2.394529168796887
    success: 0.0
    robustness: 0.0234375
  paper_validation:
    headline: 41.00874557472966
    success: 0.0
    robustness: 0.0
  validated_sets: 21
  simulated_periods: 9968400
  cpu_seconds: 4.1
making_cost:
  simulated_periods: 57067200
  cpu_seconds: 26.7
  search:
    simulated_periods: 47098800
    cpu_seconds: 22.6
  choice:
    simulated_periods: 9968400
    cpu_seconds: 4.1
  studies:
  - study: vpend-step/fpd/itae/s.t. itae<=40.97/robust48-mean-suite
    trials: 500
    simulated_periods: 24296160
    cpu_seconds: 11.4
  - study: vpend-step/fpd/itae/s.t. itae<=40.97/robust48-cvar-suite
    trials: 500
    simulated_periods: 22802640
    cpu_seconds: 11.2
  choices:
  - chose: 'vpend-step/fpd: mean, trial 477'
    validated_sets: 21
    simulated_periods: 9968400
    cpu_seconds: 4.1
  reproduced: true
  check: 'the re-run repeats the shipped trials: 12500 of 12500 cells to the bit,
    every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
