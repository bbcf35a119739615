task: vpend-gerber
controller: fpd-capture
study: vpend-gerber/fpd-capture/itae/s.t. itae<=6.608/robust48-mean-suite
objectives:
- itae
source: trial 115
cost:
- 574.7430415513709
paper_cost:
- 667.9140723264944
trials: 500
trial_seconds: 106.3
params:
  Emax: 36.56001302281059
  CEAmax: 25.49929565757444
  Tmax: 4.921004958164665
  mf_width: 2.162242486275454
  Emax_medium: 76.82571193547507
  Emax_fine: 3.0003036385787683
  Tmax_medium: 2.102014822151069
  Tmax_fine: 17.815158929465134
command: python scripts/tune.py --task vpend-gerber --controller fpd-capture --robust
  48 --worlds suite --aggregate mean --failure-cost 661.4 --constraint 'itae<=6.608'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 115
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 3.102224512181479
    success: 1.0
    robustness: 0.1484375
  paper_validation:
    headline: 6.614431596414898
    success: 0.0
    robustness: 0.0
