task: dr106-step
controller: fpd
study: dr106-step/fpd/itae/s.t. itae<=36.82/robust48-cvar-suite
objectives:
- itae
source: trial 487
cost:
- 3699.697635554898
paper_cost:
- 3724.329968144758
trials: 500
trial_seconds: 113.3
params:
  Emax_1: 33.242031526923505
  Emax_2: 5.862130088370373
  Emax_3: 8.62013597185419
  CEAmax_1: 44.52108204836457
  CEAmax_2: 72.70897116742283
  CEAmax_3: 64.17865856134671
  Tmax_1: 432.0011009619815
  Tmax_2: 409.88465722646384
  Tmax_3: 144.24746020425042
  mf_width: 1.598573851520094
command: python scripts/tune.py --task dr106-step --controller fpd --robust 48 --worlds
  suite --aggregate cvar --failure-cost 3686 --constraint 'itae<=36.82' --batch 25
  --trials 500 --storage runs/robust.db --out runs/robust-cvar --no-plots
robust_choice:
  chosen: cvar, trial 487
  by: 'scripts/robust_retune.py: the 10 best trials of each study on 64 worlds of
    seed 7'
  validation:
    headline: 7.723930872668404
    success: 0.0
    robustness: 0.015625
  paper_validation:
    headline: 36.85787298994034
    success: 0.0
    robustness: 0.0
