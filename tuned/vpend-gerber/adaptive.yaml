task: vpend-gerber
controller: adaptive
study: vpend-gerber/adaptive/itae/s.t. itae<=1.001/robust48-mean-suite
objectives:
- itae
source: trial 296
cost:
- 27.819740320179893
paper_cost:
- 38.1377510208582
trials: 500
trial_seconds: 87.2
simulated_periods: 19863879
cpu_seconds: 15.3
params:
  lambda_: 0.5225225400306821
  gamma: 22.63045088953894
  sse_range: 12.163099695792114
  max_dD: 3.1383219297197655
  theta: 0.8650450164269875
  phi: 0.8800725359972806
  d_limit: 21.408900798243618
  Emax: 43.33932170169004
  CEAmax: 86.92138537859192
  Tmax: 12.109242107891978
command: python scripts/tune.py --task vpend-gerber --controller adaptive --robust
  48 --worlds suite --aggregate mean --failure-cost 100.2 --constraint 'itae<=1.001'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 296
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.5924803731847087
    success: 1.0
    robustness: 0.6875
  paper_validation:
    headline: 1.0015888532521988
    success: 1.0
    robustness: 0.6640625
  validated_sets: 24
  simulated_periods: 8863540
  cpu_seconds: 7.5
making_cost:
  simulated_periods: 51313104
  cpu_seconds: 37.5
  search:
    simulated_periods: 42449564
    cpu_seconds: 30.0
  choice:
    simulated_periods: 8863540
    cpu_seconds: 7.5
  studies:
  - study: vpend-gerber/adaptive/itae/s.t. itae<=1.001/robust48-mean-suite
    trials: 500
    simulated_periods: 19863879
    cpu_seconds: 15.3
  - study: vpend-gerber/adaptive/itae/s.t. itae<=1.001/robust48-cvar-suite
    trials: 500
    simulated_periods: 22585685
    cpu_seconds: 14.7
  choices:
  - chose: 'vpend-gerber/adaptive: mean, trial 296'
    validated_sets: 24
    simulated_periods: 8863540
    cpu_seconds: 7.5
  reproduced: true
  check: 'the re-run chose mean, trial 296, its parameters within 1.3e-16 relative
    of the shipped; the re-run repeats the shipped trials: 13500 of 13500 cells to
    the bit, every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own; its reproduction check and choice again on 05a157e, the studies resumed'
