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
