task: vpend-gerber
controller: adaptive
study: vpend-gerber/adaptive/itae/s.t. itae<=1.001/robust48-mean-suite
objectives:
- itae
source: trial 296
cost:
- 27.819740320179893
paper_cost:
- 38.1377510208582
trials: 500
trial_seconds: 87.2
params:
  lambda_: 0.5225225400306821
  gamma: 22.63045088953894
  sse_range: 12.163099695792114
  max_dD: 3.1383219297197655
  theta: 0.8650450164269875
  phi: 0.8800725359972806
  d_limit: 21.408900798243618
  Emax: 43.33932170169004
  CEAmax: 86.92138537859192
  Tmax: 12.109242107891978
command: python scripts/tune.py --task vpend-gerber --controller adaptive --robust
  48 --worlds suite --aggregate mean --failure-cost 100.2 --constraint 'itae<=1.001'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 296
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.5924803731847087
    success: 1.0
    robustness: 0.6875
  paper_validation:
    headline: 1.0015888532521988
    success: 1.0
    robustness: 0.6640625
