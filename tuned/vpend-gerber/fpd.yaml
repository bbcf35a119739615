task: vpend-gerber
controller: fpd
study: vpend-gerber/fpd/itae/s.t. itae<=28.74/robust48-cvar-suite
objectives:
- itae
source: trial 350
cost:
- 2881.2923021244137
paper_cost:
- 2906.6615913050837
trials: 500
trial_seconds: 66.1
simulated_periods: 19511800
cpu_seconds: 8.9
params:
  Emax: 5.057964409226897
  CEAmax: 60.899009620389194
  Tmax: 19.939979264472374
  mf_width: 3.863104850753481
command: python scripts/tune.py --task vpend-gerber --controller fpd --robust 48 --worlds
  suite --aggregate cvar --failure-cost 2877 --constraint 'itae<=28.74' --batch 25
  --trials 500 --storage runs/robust.db --out runs/robust-cvar --no-plots
robust_choice:
  chosen: cvar, trial 350
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 2.124603210767974
    success: 0.0
    robustness: 0.0234375
  paper_validation:
    headline: 28.768903863599313
    success: 0.0
    robustness: 0.0
  validated_sets: 21
  simulated_periods: 8707000
  cpu_seconds: 3.6
making_cost:
  simulated_periods: 49818000
  cpu_seconds: 22.0
  search:
    simulated_periods: 41111000
    cpu_seconds: 18.4
  choice:
    simulated_periods: 8707000
    cpu_seconds: 3.6
  studies:
  - study: vpend-gerber/fpd/itae/s.t. itae<=28.74/robust48-mean-suite
    trials: 500
    simulated_periods: 21599200
    cpu_seconds: 9.5
  - study: vpend-gerber/fpd/itae/s.t. itae<=28.74/robust48-cvar-suite
    trials: 500
    simulated_periods: 19511800
    cpu_seconds: 8.9
  choices:
  - chose: 'vpend-gerber/fpd: cvar, trial 350'
    validated_sets: 21
    simulated_periods: 8707000
    cpu_seconds: 3.6
  reproduced: true
  check: 'the re-run repeats the shipped trials: 12500 of 12500 cells to the bit,
    every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
