task: vpend-gerber
controller: fpd-capture
study: vpend-gerber/fpd-capture/itae/s.t. itae<=6.608/robust48-mean-suite
objectives:
- itae
source: trial 115
cost:
- 574.7430415513709
paper_cost:
- 667.9140723264944
trials: 500
trial_seconds: 106.3
simulated_periods: 21305200
cpu_seconds: 11.7
params:
  Emax: 36.56001302281059
  CEAmax: 25.49929565757444
  Tmax: 4.921004958164665
  mf_width: 2.162242486275454
  Emax_medium: 76.82571193547507
  Emax_fine: 3.0003036385787683
  Tmax_medium: 2.102014822151069
  Tmax_fine: 17.815158929465134
command: python scripts/tune.py --task vpend-gerber --controller fpd-capture --robust
  48 --worlds suite --aggregate mean --failure-cost 661.4 --constraint 'itae<=6.608'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 115
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 3.102224512181479
    success: 1.0
    robustness: 0.1484375
  paper_validation:
    headline: 6.614431596414898
    success: 0.0
    robustness: 0.0
  validated_sets: 21
  simulated_periods: 7962000
  cpu_seconds: 4.2
making_cost:
  simulated_periods: 46711200
  cpu_seconds: 26.2
  search:
    simulated_periods: 38749200
    cpu_seconds: 22.0
  choice:
    simulated_periods: 7962000
    cpu_seconds: 4.2
  studies:
  - study: vpend-gerber/fpd-capture/itae/s.t. itae<=6.608/robust48-mean-suite
    trials: 500
    simulated_periods: 21305200
    cpu_seconds: 11.7
  - study: vpend-gerber/fpd-capture/itae/s.t. itae<=6.608/robust48-cvar-suite
    trials: 500
    simulated_periods: 17444000
    cpu_seconds: 10.3
  choices:
  - chose: 'vpend-gerber/fpd-capture: mean, trial 115'
    validated_sets: 21
    simulated_periods: 7962000
    cpu_seconds: 4.2
  reproduced: true
  check: 'the re-run chose mean, trial 115, its parameters within 1.8e-16 relative
    of the shipped; the re-run repeats the shipped trials: 13500 of 13500 cells to
    the bit, every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own; its reproduction check and choice again on 05a157e, the studies resumed'
