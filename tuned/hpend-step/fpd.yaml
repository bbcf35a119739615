task: hpend-step
controller: fpd
study: hpend-step/fpd/itae/Tmax
objectives:
- itae
cost:
- 0.1031405646002507
paper_cost:
- 0.10669110673318197
trials: 40
params:
  Emax: 60.0
  CEAmax: 90.0
  Tmax: 23.10264920371478
  mf_width: 2.0
trial_seconds: 21.3
command: python scripts/tune.py --task hpend-step --controller fpd --params Tmax --trials
  40
