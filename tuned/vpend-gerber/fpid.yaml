task: vpend-gerber
controller: fpid
study: vpend-gerber/fpid/itae/s.t. itae<=4.913/robust48-mean-suite
objectives:
- itae
source: trial 378
cost:
- 171.57350658849353
paper_cost:
- 487.0809440349058
trials: 500
trial_seconds: 131.3
simulated_periods: 18063607
cpu_seconds: 14.9
params:
  Emax: 42.777681419499366
  CEAmax: 67.53090018411105
  Tmax: 18.640775211288535
  mf_width: 2.163308168220363
  Ki: 21.90981770569754
command: python scripts/tune.py --task vpend-gerber --controller fpid --robust 48
  --worlds suite --aggregate mean --failure-cost 491.8 --constraint 'itae<=4.913'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 378
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.5733247662314412
    success: 1.0
    robustness: 0.65625
  paper_validation:
    headline: 4.917596947596657
    success: 0.0
    robustness: 0.05078125
  validated_sets: 29
  simulated_periods: 10174671
  cpu_seconds: 7.8
making_cost:
  simulated_periods: 45142138
  cpu_seconds: 37.2
  search:
    simulated_periods: 34967467
    cpu_seconds: 29.4
  choice:
    simulated_periods: 10174671
    cpu_seconds: 7.8
  studies:
  - study: vpend-gerber/fpid/itae/s.t. itae<=4.913/robust48-mean-suite
    trials: 500
    simulated_periods: 18063607
    cpu_seconds: 14.9
  - study: vpend-gerber/fpid/itae/s.t. itae<=4.913/robust48-cvar-suite
    trials: 500
    simulated_periods: 16903860
    cpu_seconds: 14.5
  choices:
  - chose: 'vpend-gerber/fpid: mean, trial 378'
    validated_sets: 29
    simulated_periods: 10174671
    cpu_seconds: 7.8
  reproduced: true
  check: 'the re-run chose mean, trial 378, its parameters within 5.0e-16 relative
    of the shipped; the re-run repeats the shipped trials: 13500 of 13500 cells to
    the bit, every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own; its reproduction check and choice again on 05a157e, the studies resumed'
