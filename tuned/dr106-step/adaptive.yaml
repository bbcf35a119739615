task: dr106-step
controller: adaptive
study: dr106-step/adaptive/itae/s.t. itae<=2.834/robust48-cvar-suite
objectives:
- itae
source: trial 202
cost:
- 314.95849678279797
paper_cost:
- 293.28073578274063
trials: 500
trial_seconds: 190.9
simulated_periods: 19656880
cpu_seconds: 34.2
params:
  lambda_: 0.6321134367233322
  gamma: 126.26491091971845
  sse_range: 5.901893431448625
  max_dD: 0.7467259431518215
  theta: 0.5779635186360117
  phi: 0.8485307763405348
  d_limit: 43.62019382096208
  Emax: 89.5756910964829
  CEAmax: 84.52528547861198
  Tmax_1: 429.1073270753362
  Tmax_2: 452.0696769076576
  Tmax_3: 96.91966487403928
  listing_defect: 0.191244645913155
command: python scripts/tune.py --task dr106-step --controller adaptive --robust 48
  --worlds suite --aggregate cvar --failure-cost 283.7 --constraint 'itae<=2.834'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-cvar --no-plots
robust_choice:
  chosen: cvar, trial 202
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 2.3167679069802327
    success: 1.0
    robustness: 0.734375
  paper_validation:
    headline: 2.837038783477425
    success: 1.0
    robustness: 0.71875
  validated_sets: 31
  simulated_periods: 10037148
  cpu_seconds: 22.0
making_cost:
  simulated_periods: 49961525
  cpu_seconds: 89.5
  search:
    simulated_periods: 39924377
    cpu_seconds: 67.5
  choice:
    simulated_periods: 10037148
    cpu_seconds: 22.0
  studies:
  - study: dr106-step/adaptive/itae/s.t. itae<=2.834/robust48-mean-suite
    trials: 500
    simulated_periods: 20267497
    cpu_seconds: 33.3
  - study: dr106-step/adaptive/itae/s.t. itae<=2.834/robust48-cvar-suite
    trials: 500
    simulated_periods: 19656880
    cpu_seconds: 34.2
  choices:
  - chose: 'dr106-step/adaptive: cvar, trial 202'
    validated_sets: 31
    simulated_periods: 10037148
    cpu_seconds: 22.0
  reproduced: true
  check: 'the re-run repeats the shipped trials: 28492 of 28500 cells to the bit,
    every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
