# The shipped fuzzy sets scripts/robust_retune.py re-tunes: per set, what a failed world adds to
# its cost (ten times the paper set's nominal cost on the task's tuning metric; on the swing-up,
# whose cost already adds the horizon to a failure, ten seconds) and the bound on the nominal
# headline the saved set must meet (just below the paper set's; on the swing-up, whose paper
# set does not catch, below energy-lqr's catch at 3.03 s).
- {task: dr106-step, controller: adaptive, failure_cost: 28.37, constraint: 'itae<=2.834'}
- {task: dr106-step, controller: fpd, failure_cost: 368.6, constraint: 'itae<=36.82'}
- {task: dr106-step, controller: fpid, failure_cost: 44.3, constraint: 'itae<=4.425'}
- {task: hpend-step, controller: adaptive, failure_cost: 2.283, constraint: 'itae<=0.2281'}
- {task: hpend-step, controller: fpd, failure_cost: 1.067, constraint: 'itae<=0.1066'}
- {task: hpend-step, controller: fpd-capture, failure_cost: 1.053, constraint: 'itae<=0.1052'}
- {task: vpend-step, controller: adaptive, failure_cost: 7.663, constraint: 'itae<=0.7655'}
- {task: vpend-step, controller: fpd, failure_cost: 410.1, constraint: 'itae<=40.97'}
- {task: vpend-step, controller: fpd-capture, failure_cost: 84.18, constraint: 'itae<=8.41'}
- {task: vpend-step, controller: fpid, failure_cost: 43.18, constraint: 'itae<=4.314'}
- {task: vpend-gerber, controller: adaptive, failure_cost: 10.02, constraint: 'itae<=1.001'}
- {task: vpend-gerber, controller: fpd, failure_cost: 287.7, constraint: 'itae<=28.74'}
- {task: vpend-gerber, controller: fpd-capture, failure_cost: 66.14, constraint: 'itae<=6.608'}
- {task: vpend-gerber, controller: fpid, failure_cost: 49.18, constraint: 'itae<=4.913'}
- {task: pendubot-balance, controller: pendubot-fuzzy, failure_cost: 0.1013, constraint: 'ise<=0.01012'}
- {task: pendubot-swingup, controller: pendubot-fuzzy, failure_cost: 10, constraint: 'swingup_time<=3'}
- {task: pendubot-track, controller: pendubot-ts, failure_cost: 0.512, constraint: 'ise<=0.05115'}
