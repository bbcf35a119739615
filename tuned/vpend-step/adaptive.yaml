task: vpend-step
controller: adaptive
study: vpend-step/adaptive/itae/s.t. itae<=0.7655/robust48-mean-suite
objectives:
- itae
source: trial 62
cost:
- 24.064636960435504
paper_cost:
- 29.395369802911482
trials: 500
trial_seconds: 94.6
simulated_periods: 27772403
cpu_seconds: 19.6
params:
  lambda_: 0.25248048019618957
  gamma: 10.510374602130732
  sse_range: 0.21630018328955947
  max_dD: 0.03064426469342844
  theta: 0.35526879388394916
  phi: 1.0150194829741148
  d_limit: 45.04277345348609
  Emax: 70.88486054316063
  CEAmax: 16.15522967261196
  Tmax: 8.835674643356414
command: python scripts/tune.py --task vpend-step --controller adaptive --robust 48
  --worlds suite --aggregate mean --failure-cost 76.63 --constraint 'itae<=0.7655'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 62
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.5562270961226482
    success: 1.0
    robustness: 0.671875
  paper_validation:
    headline: 0.766257274366928
    success: 1.0
    robustness: 0.6640625
  validated_sets: 30
  simulated_periods: 13541275
  cpu_seconds: 9.2
making_cost:
  simulated_periods: 68566283
  cpu_seconds: 48.0
  search:
    simulated_periods: 55025008
    cpu_seconds: 38.8
  choice:
    simulated_periods: 13541275
    cpu_seconds: 9.2
  studies:
  - study: vpend-step/adaptive/itae/s.t. itae<=0.7655/robust48-mean-suite
    trials: 500
    simulated_periods: 27772403
    cpu_seconds: 19.6
  - study: vpend-step/adaptive/itae/s.t. itae<=0.7655/robust48-cvar-suite
    trials: 500
    simulated_periods: 27252605
    cpu_seconds: 19.2
  choices:
  - chose: 'vpend-step/adaptive: mean, trial 62'
    validated_sets: 30
    simulated_periods: 13541275
    cpu_seconds: 9.2
  reproduced: true
  check: 'the re-run chose mean, trial 62, its parameters within 2.2e-16 relative
    of the shipped; the re-run repeats the shipped trials: 13500 of 13500 cells to
    the bit, every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own; its reproduction check and choice again on 05a157e, the studies resumed'
