# The shipped fuzzy sets scripts/robust_retune.py re-tunes: per set, what a failed world adds to
# its cost (a hundred times the paper set's nominal cost on the task's tuning metric, so that the
# number of failed worlds decides before speed does; on the swing-up, whose cost is in seconds,
# 100 s) and the bound on the nominal headline the saved set must meet (just below the paper
# set's; on the swing-up, whose paper set does not catch, below energy-lqr's catch at 3.03 s).
# Measured: with ten times the paper's cost, dr106-step adaptive's choice was faster (ITAE 1.81
# against 2.84) and less robust than the paper set (0.71 against 0.75 on the suite).
# On pendubot-balance a perturbed world's ISE is some 300 times the nominal one (the paper set's
# mean cost over the study's worlds is 1.78 against 0.0047 nominal), so a hundred times the
# nominal cost did not make failures decide: the paper set, the most robust of the study, ranked
# below 450 others. There a failed world costs 100, and the search is the balancing law and the
# catch, the gains within about a third and three times the printed ones (with all twenty
# parameters and their full ranges, 500 trials found nothing as robust as the paper set).
# Its worlds sit at the ends of the suite's spans half the time (`world_ends`, in the studies and
# the validation): drawn inside the spans only, the chosen set lost the one suite world with the
# Pendubot's theta3 x0.75, a corner a draw within x0.75-x1.25 of one of six parameters seldom
# reaches (suite robustness 0.60 against the paper set's 0.61).
# `tag` names the studies (TASK/CONTROLLER/TAG-AGGREGATE) where the settings differ from the
# first round's, whose studies keep their names.
# In the order the script runs them: first the sets whose nominal tuning had lost robustness.
# The swing-up is tuned in two stages. The first searches its eight swing-up numbers (the pump,
# as `make tune` does), 1,500 trials (500 gave the same choice): caught at 2.47 s, suite
# robustness 0.43 (0.41 unseen) against energy-lqr's 0.48 (0.42). Its choice is copied to
# tuned/robust_bases/pendubot-swingup/pendubot-fuzzy.yaml, the base of the second stage, which
# keeps that pump and searches the balancing law and the catch (the gains within a third and
# three times the printed ones, which holds the LQR's), so every trial swings up the same way
# and the search is on what holds the top: torque noise and actuator lags, where the first
# stage lost to energy-lqr. Measured, the choices' suite robustness (unseen in brackets): the
# second stage 0.53 (0.52), caught at 2.35 s. Tried and left: the first stage with world_ends 0.5
# (0.45 (0.33) after 1,500 trials); the pump and the catch at once (11 parameters: 7 of 500
# trials within 3 s, a choice of 0.29); the pump and the balancing gains at once (13, or 16 with
# the catch on full ranges and 1,000 trials): no trial within 3 s.
- {task: hpend-step, controller: adaptive, failure_cost: 22.83, constraint: 'itae<=0.2281'}
- {task: hpend-step, controller: fpd, failure_cost: 10.67, constraint: 'itae<=0.1066'}
- {task: pendubot-track, controller: pendubot-ts, failure_cost: 5.12, constraint: 'ise<=0.05115'}
- {task: pendubot-swingup, controller: pendubot-fuzzy, failure_cost: 100, constraint: 'swingup_time<=3', trials: 1500}
- {task: pendubot-swingup, controller: pendubot-fuzzy, failure_cost: 100, constraint: 'swingup_time<=3', tag: catch-stage,
   base: tuned/robust_bases/pendubot-swingup/pendubot-fuzzy.yaml,
   params: [kp1, kd1, kp2, kd2, lambda_b, catch_q1, catch_q2, catch_torque],
   ranges: ['kp1=0.3:3', 'kd1=1.5:12', 'kp2=7:60', 'kd2=1:8', 'lambda_b=0.5:0.95']}
- {task: pendubot-balance, controller: pendubot-fuzzy, failure_cost: 100, constraint: 'ise<=0.01012', tag: F100-catch-ends, world_ends: 0.5,
   params: [kp1, kd1, kp2, kd2, lambda_b, catch_q1, catch_q2, catch_torque],
   ranges: ['kp1=0.3:3', 'kd1=1.5:12', 'kp2=7:60', 'kd2=1:8', 'lambda_b=0.5:0.95']}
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
