task: hpend-step
controller: fpd-capture
study: hpend-step/fpd-capture/itae/s.t. itae<=0.1052/robust48-cvar-suite
objectives:
- itae
source: trial 289
cost:
- 84.7268185223624
paper_cost:
- 106.00426894497832
trials: 500
trial_seconds: 19.9
simulated_periods: 5508915
cpu_seconds: 6.7
params:
  Emax: 13.508518411820226
  CEAmax: 82.6589692554091
  Tmax: 14.044847298069163
  mf_width: 3.123740114248988
  Emax_medium: 4.062146407740922
  Emax_fine: 33.65482957903011
  Tmax_medium: 7.309300674103794
  Tmax_fine: 25.817750062615872
command: python scripts/tune.py --task hpend-step --controller fpd-capture --robust
  48 --worlds suite --aggregate cvar --failure-cost 10.53 --constraint 'itae<=0.1052'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-cvar --no-plots
robust_choice:
  chosen: cvar, trial 289
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.0982260256655234
    success: 1.0
    robustness: 0.46875
  paper_validation:
    headline: 0.1053243813556894
    success: 1.0
    robustness: 0.30859375
  validated_sets: 30
  simulated_periods: 2402255
  cpu_seconds: 2.2
making_cost:
  simulated_periods: 13422371
  cpu_seconds: 17.0
  search:
    simulated_periods: 11020116
    cpu_seconds: 14.8
  choice:
    simulated_periods: 2402255
    cpu_seconds: 2.2
  studies:
  - study: hpend-step/fpd-capture/itae/s.t. itae<=0.1052/robust48-mean-suite
    trials: 500
    simulated_periods: 5511201
    cpu_seconds: 8.1
  - study: hpend-step/fpd-capture/itae/s.t. itae<=0.1052/robust48-cvar-suite
    trials: 500
    simulated_periods: 5508915
    cpu_seconds: 6.7
  choices:
  - chose: 'hpend-step/fpd-capture: cvar, trial 289'
    validated_sets: 30
    simulated_periods: 2402255
    cpu_seconds: 2.2
  reproduced: true
  check: 'the re-run chose cvar, trial 289, its parameters within 1.4e-16 relative
    of the shipped; the re-run repeats the shipped trials: 13500 of 13500 cells to
    the bit, every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own; its reproduction check and choice again on 05a157e, the studies resumed'
