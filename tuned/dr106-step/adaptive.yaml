task: dr106-step
controller: adaptive
study: dr106-step/adaptive/itae/s.t. itae<=2.834/robust48-mean-suite
objectives:
- itae
source: trial 466
cost:
- 79.8037612985129
paper_cost:
- 85.90265414414091
trials: 500
trial_seconds: 197.7
params:
  lambda_: 0.4582945034216178
  gamma: 53.318644270918256
  sse_range: 7.376139636542749
  max_dD: 0.7481953814044948
  theta: 0.6111531493040462
  phi: 0.9317179059345394
  d_limit: 29.690084476736626
  Emax: 66.28719272169468
  CEAmax: 88.37144511446648
  Tmax_1: 446.37162247141686
  Tmax_2: 395.8705154009298
  Tmax_3: 107.40989175062387
  listing_defect: 0.09685662731517083
command: python scripts/tune.py --task dr106-step --controller adaptive --robust 48
  --worlds suite --aggregate mean --failure-cost 283.7 --constraint 'itae<=2.834'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 466
  by: 'scripts/robust_retune.py: the 10 best trials of each study on 64 worlds of
    seed 7'
  validation:
    headline: 2.6817322851336285
    success: 1.0
    robustness: 0.734375
  paper_validation:
    headline: 2.837038783477425
    success: 1.0
    robustness: 0.71875
