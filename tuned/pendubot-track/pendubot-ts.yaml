task: pendubot-track
controller: pendubot-ts
study: pendubot-track/pendubot-ts/ise
objectives:
- ise
cost:
- 0.01446620977809045
paper_cost:
- 0.05120391559410317
trials: 30
trial_seconds: 11.8
params:
  n_side: 3.4116343667553255
  spacing: 0.06606102519956494
  q_angle: 238.13133297360645
  q_velocity: 0.01006150423128237
  r: 0.003223559750176232
command: python scripts/tune.py --task pendubot-track --controller pendubot-ts --trials
  30
