task: pendubot-track
controller: pendubot-ts
study: pendubot-track/pendubot-ts/ise/s.t. ise<=0.05115/robust48-mean-suite
objectives:
- ise
source: trial 15
cost:
- 2.321096797214874
paper_cost:
- 2.5012333604614576
trials: 500
trial_seconds: 287.3
params:
  n_side: 3.905837860053583
  spacing: 0.40148840123577617
  q_angle: 725.3815900686044
  q_velocity: 4.256700735530978
  r: 27.26349171289777
command: python scripts/tune.py --task pendubot-track --controller pendubot-ts --robust
  48 --worlds suite --aggregate mean --failure-cost 5.12 --constraint 'ise<=0.05115'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 15
  by: 'scripts/robust_retune.py: of each study''s trials that beat the paper headline,
    the 10 cheapest and 10 most robust, on 256 worlds of seed 7'
  validation:
    headline: 0.024557796636810934
    success: 1.0
    robustness: 0.796875
  paper_validation:
    headline: 0.05120391559410318
    success: 1.0
    robustness: 0.67578125
