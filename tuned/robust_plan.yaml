# The shipped fuzzy sets scripts/robust_retune.py re-tunes: per set, what a failed world adds to
# its cost (a hundred times the paper set's nominal cost on the task's tuning metric, so that the
# number of failed worlds decides before speed does; on the swing-up, whose cost is in seconds,
# 100 s) and the bound on the nominal headline the saved set must meet (just below the paper
# set's; on the swing-up, whose paper set does not catch, below energy-lqr's catch at 3.03 s).
# Measured: with ten times the paper's cost, dr106-step adaptive's choice was faster (ITAE 1.81
# against 2.84) and less robust than the paper set (0.71 against 0.75 on the suite).
# In the order the script runs them: first the sets whose nominal tuning had lost robustness. The
# swing-up searches its eight swing-up numbers (as `make tune` does): searching its balancing gains
# and catch as well (16 parameters, 1,000 trials) found no set that catches within 3 s.
- {task: hpend-step, controller: adaptive, failure_cost: 22.83, constraint: 'itae<=0.2281'}
- {task: hpend-step, controller: fpd, failure_cost: 10.67, constraint: 'itae<=0.1066'}
- {task: pendubot-track, controller: pendubot-ts, failure_cost: 5.12, constraint: 'ise<=0.05115'}
- {task: pendubot-swingup, controller: pendubot-fuzzy, failure_cost: 100, constraint: 'swingup_time<=3'}
- {task: pendubot-balance, controller: pendubot-fuzzy, failure_cost: 1.013, constraint: 'ise<=0.01012'}
- {task: vpend-gerber, controller: fpd-capture, failure_cost: 661.4, constraint: 'itae<=6.608'}
- {task: dr106-step, controller: adaptive, failure_cost: 283.7, constraint: 'itae<=2.834'}
- {task: dr106-step, controller: fpd, failure_cost: 3686, constraint: 'itae<=36.82'}
- {task: dr106-step, controller: fpid, failure_cost: 443, constraint: 'itae<=4.425'}
- {task: hpend-step, controller: fpd-capture, failure_cost: 10.53, constraint: 'itae<=0.1052'}
- {task: vpend-step, controller: adaptive, failure_cost: 76.63, constraint: 'itae<=0.7655'}
- {task: vpend-step, controller: fpd, failure_cost: 4101, constraint: 'itae<=40.97'}
- {task: vpend-step, controller: fpd-capture, failure_cost: 841.8, constraint: 'itae<=8.41'}
- {task: vpend-step, controller: fpid, failure_cost: 431.8, constraint: 'itae<=4.314'}
- {task: vpend-gerber, controller: adaptive, failure_cost: 100.2, constraint: 'itae<=1.001'}
- {task: vpend-gerber, controller: fpd, failure_cost: 2877, constraint: 'itae<=28.74'}
- {task: vpend-gerber, controller: fpid, failure_cost: 491.8, constraint: 'itae<=4.913'}
