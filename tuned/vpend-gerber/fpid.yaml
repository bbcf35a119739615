task: vpend-gerber
controller: fpid
study: vpend-gerber/fpid/itae/s.t. itae<=4.913/robust48-mean-suite
objectives:
- itae
source: trial 357
cost:
- 171.63350101861158
paper_cost:
- 487.0809440349058
trials: 500
trial_seconds: 131.3
params:
  Emax: 29.51464340713272
  CEAmax: 61.33078056459606
  Tmax: 19.579828419506892
  mf_width: 2.1853792878259175
  Ki: 23.438797514300028
command: python scripts/tune.py --task vpend-gerber --controller fpid --robust 48
  --worlds suite --aggregate mean --failure-cost 491.8 --constraint 'itae<=4.913'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 357
  by: 'scripts/robust_retune.py: the 10 best trials of each study on 64 worlds of
    seed 7'
  validation:
    headline: 0.4724879531413281
    success: 1.0
    robustness: 0.625
  paper_validation:
    headline: 4.917596947596657
    success: 0.0
    robustness: 0.046875
