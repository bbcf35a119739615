task: dr106-step
controller: fpid
study: dr106-step/fpid/itae/s.t. itae<=4.425/robust48-cvar-suite
objectives:
- itae
source: trial 330
cost:
- 477.1295525649697
paper_cost:
- 449.67494510042553
trials: 500
trial_seconds: 107.0
simulated_periods: 11377947
cpu_seconds: 19.5
params:
  Emax_1: 54.254925001803585
  Emax_2: 45.88289518501293
  Emax_3: 52.525953585049976
  CEAmax_1: 61.92758138274037
  CEAmax_2: 81.96088409804524
  CEAmax_3: 81.40801041664247
  Tmax_1: 490.29690479948374
  Tmax_2: 483.42414296127924
  Tmax_3: 104.54720832436458
  mf_width: 2.279825757652787
  Ki_1: 0.2814483720170269
  Ki_2: 5.377134033414849
  Ki_3: 8.362896744069204
command: python scripts/tune.py --task dr106-step --controller fpid --robust 48 --worlds
  suite --aggregate cvar --failure-cost 443 --constraint 'itae<=4.425' --batch 25
  --trials 500 --storage runs/robust.db --out runs/robust-cvar --no-plots
robust_choice:
  chosen: cvar, trial 330
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 3.271279505859778
    success: 1.0
    robustness: 0.69921875
  paper_validation:
    headline: 4.429793776203944
    success: 1.0
    robustness: 0.65625
  validated_sets: 7
  simulated_periods: 1758889
  cpu_seconds: 3.2
making_cost:
  simulated_periods: 24506017
  cpu_seconds: 48.5
  search:
    simulated_periods: 22747128
    cpu_seconds: 45.3
  choice:
    simulated_periods: 1758889
    cpu_seconds: 3.2
  studies:
  - study: dr106-step/fpid/itae/s.t. itae<=4.425/robust48-mean-suite
    trials: 500
    simulated_periods: 11369181
    cpu_seconds: 25.8
  - study: dr106-step/fpid/itae/s.t. itae<=4.425/robust48-cvar-suite
    trials: 500
    simulated_periods: 11377947
    cpu_seconds: 19.5
  choices:
  - chose: 'dr106-step/fpid: cvar, trial 330'
    validated_sets: 7
    simulated_periods: 1758889
    cpu_seconds: 3.2
  reproduced: true
  check: 'the re-run repeats the shipped trials: 28500 of 28500 cells to the bit,
    every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
