task: dr106-step
controller: fpd
study: dr106-step/fpd/itae
objectives:
- itae
cost:
- 22.096484593344147
paper_cost:
- 36.85787298994034
trials: 60
trial_seconds: 13.5
params:
  Emax_1: 62.782990565711124
  Emax_2: 30.040118227891497
  Emax_3: 24.706376980604837
  CEAmax_1: 55.47861776867643
  CEAmax_2: 43.753381460962586
  CEAmax_3: 43.166481562756154
  Tmax_1: 398.87631838027096
  Tmax_2: 484.9309736628643
  Tmax_3: 98.00453214405184
  mf_width: 2.8341604452850824
command: python scripts/tune.py --task dr106-step --controller fpd --trials 60
