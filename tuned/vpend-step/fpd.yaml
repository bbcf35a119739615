task: vpend-step
controller: fpd
study: vpend-step/fpd/itae/s.t. itae<=40.97/robust48-mean-suite
objectives:
- itae
source: trial 477
cost:
- 4104.398772260845
paper_cost:
- 4141.3427334207445
trials: 500
trial_seconds: 66.1
params:
  Emax: 5.115070686692184
  CEAmax: 62.89974313734414
  Tmax: 19.54854077858236
  mf_width: 2.0858825630121904
command: python scripts/tune.py --task vpend-step --controller fpd --robust 48 --worlds
  suite --aggregate mean --failure-cost 4101 --constraint 'itae<=40.97' --batch 25
  --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 477
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 2.394529168796887
    success: 0.0
    robustness: 0.0234375
  paper_validation:
    headline: 41.00874557472966
    success: 0.0
    robustness: 0.0
