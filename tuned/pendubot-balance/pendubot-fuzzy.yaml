task: pendubot-balance
controller: pendubot-fuzzy
study: pendubot-balance/pendubot-fuzzy/ise/s.t. ise<=0.01012/robust48-mean-suite
objectives:
- ise
source: trial 454
cost:
- 1.3426222482968133
paper_cost:
- 1.7815283132517103
trials: 500
trial_seconds: 235.8
params:
  k1: 1.8936677581128054
  k2: 0.2373806000539601
  k3: 1.585336478591934
  k4: 0.247785726969051
  mu1: 0.9482331549177287
  mu2: 0.2060153313865394
  lam: 0.005791134463155768
  G: 31.18872292013421
  kp1: 17.119864678869625
  kd1: 6.042683488006917
  kp2: 44.85867141596945
  kd2: 4.725071791710504
  lambda_b: 0.6813854341339339
  catch_q1: 0.30628404844026164
  catch_q2: 0.22174556115258143
  catch_torque: 5.277096835195274
  dither_amplitude: 0.1694053711565059
  dither_frequency: 108.29366763864451
  dither_offset: 0.05369950488671199
  dither_band: 0.9669430171546739
command: python scripts/tune.py --task pendubot-balance --controller pendubot-fuzzy
  --robust 48 --worlds suite --aggregate mean --failure-cost 1.013 --constraint 'ise<=0.01012'
  --batch 25 --trials 500 --storage runs/robust.db --out runs/robust-mean --no-plots
robust_choice:
  chosen: mean, trial 454
  by: 'scripts/robust_retune.py: the 10 best trials of each study on 64 worlds of
    seed 7'
  validation:
    headline: 0.008328642177927706
    success: 1.0
    robustness: 0.515625
  paper_validation:
    headline: 0.010126170128866125
    success: 1.0
    robustness: 0.625
