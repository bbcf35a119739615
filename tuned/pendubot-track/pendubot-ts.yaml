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
simulated_periods: 47758369
cpu_seconds: 51.4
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
  validated_sets: 33
  simulated_periods: 25590764
  cpu_seconds: 66.1
making_cost:
  simulated_periods: 121069867
  cpu_seconds: 166.4
  search:
    simulated_periods: 95479103
    cpu_seconds: 100.3
  choice:
    simulated_periods: 25590764
    cpu_seconds: 66.1
  studies:
  - study: pendubot-track/pendubot-ts/ise/s.t. ise<=0.05115/robust48-mean-suite
    trials: 500
    simulated_periods: 47758369
    cpu_seconds: 51.4
  - study: pendubot-track/pendubot-ts/ise/s.t. ise<=0.05115/robust48-cvar-suite
    trials: 500
    simulated_periods: 47720734
    cpu_seconds: 48.9
  choices:
  - chose: 'pendubot-track/pendubot-ts: mean, trial 15'
    validated_sets: 33
    simulated_periods: 25590764
    cpu_seconds: 66.1
  reproduced: true
  check: 'the re-run repeats the shipped trials: 18352 of 18500 cells to the bit,
    every state and share of successes, the values within 9.5e-06 relative'
  measured: 'python scripts/robust_retune.py --record-cost --jobs 1 --storage FRESH.db
    --out OUT: both studies and the choice of every set of the plan, on 3af7502 (an
    AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds: each process''s
    own'
