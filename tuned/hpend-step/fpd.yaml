task: hpend-step
controller: fpd
study: hpend-step/fpd/itae/s.t. itae<=0.1066/robust48-mean-suite
objectives:
- itae
source: trial 411
cost:
- 29.25082205304672
paper_cost:
- 29.15281785084622
trials: 500
trial_seconds: 31.0
simulated_periods: 5529006
cpu_seconds: 4.8
params:
  Emax: 54.143304329645844
  CEAmax: 88.57358340139454
  Tmax: 17.751372783492055
  mf_width: 2.7149455009940033
command: python scripts/tune.py --task hpend-step --controller fpd --robust 48 --worlds
  suite --aggregate mean --failure-cost 10.67 --constraint 'itae<=0.1066' --batch
  25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 411
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.09513175338194624
    success: 1.0
    robustness: 0.49609375
  paper_validation:
    headline: 0.10669110673318197
    success: 1.0
    robustness: 0.47265625
  validated_sets: 27
  simulated_periods: 2046625
  cpu_seconds: 1.7
making_cost:
  simulated_periods: 13104582
  cpu_seconds: 11.0
  search:
    simulated_periods: 11057957
    cpu_seconds: 9.3
  choice:
    simulated_periods: 2046625
    cpu_seconds: 1.7
  studies:
  - study: hpend-step/fpd/itae/s.t. itae<=0.1066/robust48-mean-suite
    trials: 500
    simulated_periods: 5529006
    cpu_seconds: 4.8
  - study: hpend-step/fpd/itae/s.t. itae<=0.1066/robust48-cvar-suite
    trials: 500
    simulated_periods: 5528951
    cpu_seconds: 4.5
  choices:
  - chose: 'hpend-step/fpd: mean, trial 411'
    validated_sets: 27
    simulated_periods: 2046625
    cpu_seconds: 1.7
  reproduced: true
  check: 'the re-run repeats the shipped trials: 13499 of 13500 cells to the bit,
    every state and share of successes, the values within 1.4e-16 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
