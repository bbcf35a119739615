task: hpend-step
controller: adaptive
study: hpend-step/adaptive/itae/s.t. itae<=0.2281/robust48-mean-suite
objectives:
- itae
source: trial 452
cost:
- 45.58647774134294
paper_cost:
- 37.925718831171196
trials: 500
trial_seconds: 54.5
simulated_periods: 4956660
cpu_seconds: 7.3
params:
  lambda_: 0.7493268073894322
  gamma: 922.8353205342387
  sse_range: 5.474606574738475
  max_dD: 2.8530355729803905
  theta: 0.4467084288726354
  phi: 0.7257745704312107
  d_limit: 1.5305460285888306
  Emax: 104.35823841368867
  CEAmax: 81.82482441710442
  Tmax: 21.763375090085482
command: python scripts/tune.py --task hpend-step --controller adaptive --robust 48
  --worlds suite --aggregate mean --failure-cost 22.83 --constraint 'itae<=0.2281'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 452
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.14537363289060293
    success: 1.0
    robustness: 0.45703125
  paper_validation:
    headline: 0.228317454303982
    success: 1.0
    robustness: 0.43359375
  validated_sets: 31
  simulated_periods: 2313478
  cpu_seconds: 3.2
making_cost:
  simulated_periods: 12223497
  cpu_seconds: 20.3
  search:
    simulated_periods: 9910019
    cpu_seconds: 17.1
  choice:
    simulated_periods: 2313478
    cpu_seconds: 3.2
  studies:
  - study: hpend-step/adaptive/itae/s.t. itae<=0.2281/robust48-mean-suite
    trials: 500
    simulated_periods: 4956660
    cpu_seconds: 7.3
  - study: hpend-step/adaptive/itae/s.t. itae<=0.2281/robust48-cvar-suite
    trials: 500
    simulated_periods: 4953359
    cpu_seconds: 9.8
  choices:
  - chose: 'hpend-step/adaptive: mean, trial 452'
    validated_sets: 31
    simulated_periods: 2313478
    cpu_seconds: 3.2
  reproduced: true
  check: 'the re-run repeats the shipped trials: 13487 of 13500 cells to the bit,
    every state and share of successes, the values within 6.5e-15 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
