task: dr106-step
controller: adaptive
study: dr106-step/adaptive/itae
objectives:
- itae
cost:
- 1.7498345142699785
paper_cost:
- 2.837038783477425
trials: 40
trial_seconds: 13.5
params:
  lambda_: 0.38109737003435956
  gamma: 20.17199343574915
  sse_range: 4.508822404833423
  max_dD: 0.5673345444414069
  theta: 0.8801872801338412
  phi: 1.0935273471760656
  d_limit: 26.260362097628594
  Emax: 15.147168784578485
  CEAmax: 66.37020619421294
  Tmax_1: 454.9843602201449
  Tmax_2: 439.1326949632142
  Tmax_3: 131.52078447578916
  listing_defect: 0.10279628978398946
command: python scripts/tune.py --task dr106-step --controller adaptive --trials 40
