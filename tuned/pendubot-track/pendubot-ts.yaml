task: pendubot-track
controller: pendubot-ts
study: pendubot-track/pendubot-ts/ise/s.t. ise<=0.05115/robust48-mean-suite
objectives:
- ise
source: trial 454
cost:
- 1.7603882438469896
paper_cost:
- 2.5012333604614576
trials: 500
trial_seconds: 287.3
params:
  n_side: 2.8509214689914626
  spacing: 0.24291258674532135
  q_angle: 0.4974981821130421
  q_velocity: 0.0024088064559175545
  r: 157.64269081336647
command: python scripts/tune.py --task pendubot-track --controller pendubot-ts --robust
  48 --worlds suite --aggregate mean --failure-cost 5.12 --constraint 'ise<=0.05115'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 454
  by: 'scripts/robust_retune.py: the 10 best trials of each study on 64 worlds of
    seed 7'
  validation:
    headline: 0.028845085651649054
    success: 1.0
    robustness: 0.6875
  paper_validation:
    headline: 0.05120391559410318
    success: 1.0
    robustness: 0.703125
