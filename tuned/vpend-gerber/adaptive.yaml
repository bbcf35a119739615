task: vpend-gerber
controller: adaptive
study: vpend-gerber/adaptive/itae
objectives:
- itae
cost:
- 0.34322768503569046
paper_cost:
- 1.0015888532521988
trials: 60
trial_seconds: 16.8
params:
  lambda_: 0.516105799508461
  gamma: 30.395938248447028
  sse_range: 0.9481209991427589
  max_dD: 0.46172360037773813
  theta: 0.8519012848692007
  phi: 0.8634551627252375
  d_limit: 38.867665745827985
  Emax: 41.58313427262363
  CEAmax: 48.74968016858854
  Tmax: 18.358791123913477
command: python scripts/tune.py --task vpend-gerber --controller adaptive --trials
  60
