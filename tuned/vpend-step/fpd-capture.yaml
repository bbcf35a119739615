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
simulated_periods: 66480
cpu_seconds: 3.7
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
making_cost:
  simulated_periods: 37651440
  cpu_seconds: 27.8
  search:
    simulated_periods: 37651440
    cpu_seconds: 26.6
  choice:
    simulated_periods: 0
    cpu_seconds: 1.2
  studies:
  - study: vpend-step/fpd-capture/itae/s.t. itae<=8.41/robust48-mean-suite
    trials: 500
    simulated_periods: 17945760
    cpu_seconds: 9.8
    result: 'robust attempt, not shipped: no trial of either study meets its constraint'
  - study: vpend-step/fpd-capture/itae/s.t. itae<=8.41/robust48-cvar-suite
    trials: 500
    simulated_periods: 19639200
    cpu_seconds: 13.1
    result: 'robust attempt, not shipped: no trial of either study meets its constraint'
  - study: vpend-step/fpd-capture/itae
    trials: 60
    simulated_periods: 66480
    cpu_seconds: 3.7
  choices:
  - chose: 'vpend-step/fpd-capture: nothing (no trial of either study meets its constraint)'
    validated_sets: 0
    simulated_periods: 0
    cpu_seconds: 1.2
  measured: 'python scripts/tuned_recheck.py --record-cost --only vpend-step/fpd-capture,
    on ac5dcb4 (an AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds:
    each study process''s own'
  reproduced: true
  check: the re-run saved the shipped parameters, within 1.7e-16 relative
