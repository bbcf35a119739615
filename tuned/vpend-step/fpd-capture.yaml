task: vpend-step
controller: fpd-capture
study: vpend-step/fpd-capture/itae
objectives:
- itae
cost:
- 0.8084885133758677
paper_cost:
- 8.418303110846654
trials: 60
trial_seconds: 14.0
params:
  Emax: 7.992720162934654
  CEAmax: 75.40154899153433
  Tmax: 16.467319102036193
  mf_width: 1.3357693549718548
  Emax_medium: 2.8971717990172947
  Emax_fine: 1.2664818923796417
  Tmax_medium: 16.493912248009835
  Tmax_fine: 17.750551901281497
command: python scripts/tune.py --task vpend-step --controller fpd-capture --trials
  60
