task: hpend-step
controller: fpd-capture
study: hpend-step/fpd-capture/itae
objectives:
- itae
cost:
- 0.035986118528774085
paper_cost:
- 0.1053243813556894
trials: 60
trial_seconds: 9.0
params:
  Emax: 37.893067781876475
  CEAmax: 76.82933105322829
  Tmax: 53.84528144052076
  mf_width: 3.3947143670142763
  Emax_medium: 43.4366072166454
  Emax_fine: 26.17492538183016
  Tmax_medium: 17.127893425900464
  Tmax_fine: 32.96459466007307
command: python scripts/tune.py --task hpend-step --controller fpd-capture --trials
  60
