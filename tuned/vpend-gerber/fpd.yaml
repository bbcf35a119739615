task: vpend-gerber
controller: fpd
study: vpend-gerber/fpd/itae
objectives:
- itae
cost:
- 2.217999067598223
paper_cost:
- 28.768903863599316
trials: 60
trial_seconds: 12.2
params:
  Emax: 5.167768468958314
  CEAmax: 84.37756340256787
  Tmax: 19.523620724948874
  mf_width: 1.7800830778712435
command: python scripts/tune.py --task vpend-gerber --controller fpd --trials 60
