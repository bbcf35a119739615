task: vpend-step
controller: fpid
study: vpend-step/fpid/itae/s.t. itae<=4.314/robust48-mean-suite
objectives:
- itae
source: trial 441
cost:
- 133.19317361989772
paper_cost:
- 172.37983652253658
trials: 500
trial_seconds: 181.2
simulated_periods: 21106585
cpu_seconds: 18.7
params:
  Emax: 26.122443123842306
  CEAmax: 31.119240032606292
  Tmax: 6.281557314888511
  mf_width: 2.345857830681647
  Ki: 12.403060720349544
command: python scripts/tune.py --task vpend-step --controller fpid --robust 48 --worlds
  suite --aggregate mean --failure-cost 431.8 --constraint 'itae<=4.314' --batch 25
  --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 441
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.5112789276652168
    success: 1.0
    robustness: 0.66015625
  paper_validation:
    headline: 4.318040090628712
    success: 1.0
    robustness: 0.62109375
  validated_sets: 31
  simulated_periods: 12181584
  cpu_seconds: 9.9
making_cost:
  simulated_periods: 52866167
  cpu_seconds: 46.4
  search:
    simulated_periods: 40684583
    cpu_seconds: 36.5
  choice:
    simulated_periods: 12181584
    cpu_seconds: 9.9
  studies:
  - study: vpend-step/fpid/itae/s.t. itae<=4.314/robust48-mean-suite
    trials: 500
    simulated_periods: 21106585
    cpu_seconds: 18.7
  - study: vpend-step/fpid/itae/s.t. itae<=4.314/robust48-cvar-suite
    trials: 500
    simulated_periods: 19577998
    cpu_seconds: 17.8
  choices:
  - chose: 'vpend-step/fpid: mean, trial 441'
    validated_sets: 31
    simulated_periods: 12181584
    cpu_seconds: 9.9
  reproduced: true
  check: 'the re-run repeats the shipped trials: 13500 of 13500 cells to the bit,
    every state and share of successes, the values within 0.0e+00 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
