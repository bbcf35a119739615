task: dr106-step
controller: fpd
study: dr106-step/fpd/itae/s.t. itae<=36.82/robust48-cvar-suite
objectives:
- itae
source: trial 496
cost:
- 3703.278731014623
paper_cost:
- 3724.329968144758
trials: 500
trial_seconds: 113.3
simulated_periods: 21808833
cpu_seconds: 27.4
params:
  Emax_1: 40.86431229862904
  Emax_2: 5.747612351926059
  Emax_3: 6.513659706890602
  CEAmax_1: 38.91734212998096
  CEAmax_2: 74.94193406106989
  CEAmax_3: 52.88665293085197
  Tmax_1: 447.1886062874258
  Tmax_2: 365.011099459959
  Tmax_3: 134.54634093009818
  mf_width: 1.6302303489082992
command: python scripts/tune.py --task dr106-step --controller fpd --robust 48 --worlds
  suite --aggregate cvar --failure-cost 3686 --constraint 'itae<=36.82' --batch 25
  --trials 500 --storage runs/robust.db --out runs/robust-cvar --no-plots
robust_choice:
  chosen: cvar, trial 496
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 7.510124316956554
    success: 0.0
    robustness: 0.06640625
  paper_validation:
    headline: 36.85787298994034
    success: 0.0
    robustness: 0.0
  validated_sets: 22
  simulated_periods: 9709000
  cpu_seconds: 9.3
making_cost:
  simulated_periods: 53875466
  cpu_seconds: 64.9
  search:
    simulated_periods: 44166466
    cpu_seconds: 55.6
  choice:
    simulated_periods: 9709000
    cpu_seconds: 9.3
  studies:
  - study: dr106-step/fpd/itae/s.t. itae<=36.82/robust48-mean-suite
    trials: 500
    simulated_periods: 22357633
    cpu_seconds: 28.2
  - study: dr106-step/fpd/itae/s.t. itae<=36.82/robust48-cvar-suite
    trials: 500
    simulated_periods: 21808833
    cpu_seconds: 27.4
  choices:
  - chose: 'dr106-step/fpd: cvar, trial 496'
    validated_sets: 22
    simulated_periods: 9709000
    cpu_seconds: 9.3
  reproduced: true
  check: 'the re-run repeats the shipped trials: 26500 of 26500 cells to the bit,
    every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
