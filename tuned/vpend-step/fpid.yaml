task: vpend-step
controller: fpid
study: vpend-step/fpid/itae
objectives:
- itae
cost:
- 0.19165501578112312
paper_cost:
- 4.318040090628712
trials: 60
trial_seconds: 15.6
params:
  Emax: 23.56415468338903
  CEAmax: 49.965303507094035
  Tmax: 15.511559106437534
  mf_width: 3.6850556969947634
  Ki: 16.751099656289718
command: python scripts/tune.py --task vpend-step --controller fpid --trials 60
