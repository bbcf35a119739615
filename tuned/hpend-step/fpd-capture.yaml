task: hpend-step
controller: fpd-capture
study: hpend-step/fpd-capture/itae/s.t. itae<=0.1052/robust48-cvar-suite
objectives:
- itae
source: trial 289
cost:
- 84.7268185223624
paper_cost:
- 106.00426894497832
trials: 500
trial_seconds: 19.9
params:
  Emax: 13.508518411820226
  CEAmax: 82.6589692554091
  Tmax: 14.044847298069163
  mf_width: 3.123740114248988
  Emax_medium: 4.062146407740922
  Emax_fine: 33.65482957903011
  Tmax_medium: 7.309300674103794
  Tmax_fine: 25.817750062615872
command: python scripts/tune.py --task hpend-step --controller fpd-capture --robust
  48 --worlds suite --aggregate cvar --failure-cost 10.53 --constraint 'itae<=0.1052'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-cvar --no-plots
robust_choice:
  chosen: cvar, trial 289
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.0982260256655234
    success: 1.0
    robustness: 0.46875
  paper_validation:
    headline: 0.1053243813556894
    success: 1.0
    robustness: 0.30859375
