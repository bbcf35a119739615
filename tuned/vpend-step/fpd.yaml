task: vpend-step
controller: fpd
study: vpend-step/fpd/itae
objectives:
- itae
cost:
- 2.383018145612261
paper_cost:
- 41.00874557472966
trials: 60
trial_seconds: 13.1
params:
  Emax: 5.1164539485861695
  CEAmax: 82.57339710682928
  Tmax: 19.04474536605722
  mf_width: 2.211618527383654
command: python scripts/tune.py --task vpend-step --controller fpd --trials 60
