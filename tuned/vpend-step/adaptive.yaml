task: vpend-step
controller: adaptive
study: vpend-step/adaptive/itae/s.t. itae<=0.7655/robust48-mean-suite
objectives:
- itae
source: trial 62
cost:
- 24.064636960435504
paper_cost:
- 29.395369802911482
trials: 500
trial_seconds: 94.6
params:
  lambda_: 0.25248048019618957
  gamma: 10.510374602130732
  sse_range: 0.21630018328955947
  max_dD: 0.03064426469342844
  theta: 0.35526879388394916
  phi: 1.0150194829741148
  d_limit: 45.04277345348609
  Emax: 70.88486054316063
  CEAmax: 16.15522967261196
  Tmax: 8.835674643356414
command: python scripts/tune.py --task vpend-step --controller adaptive --robust 48
  --worlds suite --aggregate mean --failure-cost 76.63 --constraint 'itae<=0.7655'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 62
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.5562270961226482
    success: 1.0
    robustness: 0.671875
  paper_validation:
    headline: 0.766257274366928
    success: 1.0
    robustness: 0.6640625
