task: vpend-gerber
controller: fpd-capture
study: vpend-gerber/fpd-capture/itae
objectives:
- itae
cost:
- 6.614431596414898
paper_cost:
- 6.614431596414898
trials: 60
trial_seconds: 13.0
params:
  Emax: 60.0
  CEAmax: 90.0
  Tmax: 7.64
  mf_width: 2.0
  Emax_medium: 30.0
  Emax_fine: 15.0
  Tmax_medium: 15.0
  Tmax_fine: 17.0
command: python scripts/tune.py --task vpend-gerber --controller fpd-capture --trials
  60
