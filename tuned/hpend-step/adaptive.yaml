task: hpend-step
controller: adaptive
study: hpend-step/adaptive/itae/s.t. itae<=0.2281/robust48-mean-suite
objectives:
- itae
source: trial 438
cost:
- 41.10543226392267
paper_cost:
- 37.925718831171196
trials: 500
trial_seconds: 54.5
params:
  lambda_: 0.6275686694378523
  gamma: 628.7079118556198
  sse_range: 9.399085355869483
  max_dD: 2.321505640568634
  theta: 0.3546164676105472
  phi: 0.8049112592433679
  d_limit: 1.2737222769426781
  Emax: 162.7995900352649
  CEAmax: 89.0989266735675
  Tmax: 23.52751084314347
command: python scripts/tune.py --task hpend-step --controller adaptive --robust 48
  --worlds suite --aggregate mean --failure-cost 22.83 --constraint 'itae<=0.2281'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 438
  by: 'scripts/robust_retune.py: the 10 best trials of each study on 64 worlds of
    seed 7'
  validation:
    headline: 0.18908543875947084
    success: 1.0
    robustness: 0.453125
  paper_validation:
    headline: 0.228317454303982
    success: 1.0
    robustness: 0.453125
