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
