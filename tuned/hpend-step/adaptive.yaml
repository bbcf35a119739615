task: hpend-step
controller: adaptive
study: hpend-step/adaptive/itae
objectives:
- itae
cost:
- 0.06934623010393386
paper_cost:
- 0.228317454303982
trials: 60
trial_seconds: 10.3
params:
  lambda_: 0.15680346505861925
  gamma: 2.6451931762697636
  sse_range: 14.440600797282764
  max_dD: 0.5064722138404605
  theta: 0.6983774906379201
  phi: 0.6199772344467942
  d_limit: 5.142918268270331
  Emax: 38.40477498935199
  CEAmax: 78.81449440256034
  Tmax: 35.803780473249205
command: python scripts/tune.py --task hpend-step --controller adaptive --trials 60
