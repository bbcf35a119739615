# Two studies: a random search of 4096 trials (batches of 256), then CMA-ES (1536 trials,
# generations of 32) in ranges centred on its best, read from its saved file (--base).
# trials and trial_seconds count both; trial_seconds is their wall time (a batched
# study's trials run together), on one core of this machine.
task: realaigym-pendubot
controller: pendubot-fuzzy
study: realaigym-pendubot/pendubot-fuzzy/v2/cmaes-refine
objectives:
- v2
cost:
- 0.37546456713935017
paper_cost:
- 1.0
trials: 5632
trial_seconds: 282.1
simulated_periods: 23174568
cpu_seconds: 45.0
params:
  k1: 0.9054240792845064
  k2: 0.6565503715199117
  k3: 0.09540504041001006
  k4: 0.009704881851400247
  mu1: 0.9185583271257554
  mu2: 0.40166619904047507
  lam: 0.5978077413970502
  G: 6.191978529914299
  lqr_q1: 1.619307978746993
  lqr_q2: 0.045069230760786776
  lqr_dq1: 0.5090439358937812
  lqr_dq2: 0.1206058473499792
  catch_q1: 0.8796617723342306
  catch_q2: 0.3015439625893436
  catch_torque: 8.071419172924562
  handover: 0.32342456894169747
  torque_rate: 0.0
  dither_amplitude: 0.0
  dither_frequency: 20.0
  dither_offset: 0.0
  dither_band: 0.2
command: python scripts/tune.py --task realaigym-pendubot --controller pendubot-fuzzy --objective v2 --params
  k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover --range
  G=1:30 --range lqr_q1=0.001:10 --range lqr_q2=0.001:10 --range lqr_dq1=0.001:10 --range lqr_dq2=0.001:10
  --range catch_q1=0.2:1 --range catch_q2=0.2:1.5 --range catch_torque=1:12 --range handover=0:0.5 --sampler
  random --trials 4096 --batch 256 --storage runs/realaigym.db && python scripts/tune.py --task realaigym-pendubot
  --controller pendubot-fuzzy --objective v2 --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover
  --range k1=0.511063:2.04425 --range k2=0.282634:1.13054 --range k3=0.0562784:0.225114 --range k4=0.005:0.0111452
  --range mu1=0.838879:1 --range mu2=0.262785:0.462785 --range lam=0.492293:0.692293 --range G=0.5:15.5335
  --range lqr_q1=0.607625:2.4305 --range lqr_q2=0.0263041:0.105216 --range lqr_dq1=0.238324:0.953297 --range
  lqr_dq2=0.104262:0.417047 --range catch_q1=0.737639:0.935639 --range catch_q2=0.221015:0.519015 --range
  catch_torque=6.55266:8.93266 --range handover=0.261889:0.661889 --base runs/tuned/realaigym-pendubot/pendubot-fuzzy.yaml
  --sampler cmaes --trials 1536 --batch 32 --storage runs/realaigym.db --study-name realaigym-pendubot/pendubot-fuzzy/v2/cmaes-refine
making_cost:
  simulated_periods: 23174568
  cpu_seconds: 45.0
  search:
    simulated_periods: 23174568
    cpu_seconds: 45.0
  choice:
    simulated_periods: 0
    cpu_seconds: 0
  studies:
  - study: realaigym-pendubot/pendubot-fuzzy/v2/k1+k2+k3+k4+mu1+mu2+lam+G+lqr_q1+lqr_q2+lqr_dq1+lqr_dq2+catch_q1+catch_q2+catch_torque+handover
    trials: 4096
    simulated_periods: 16791559
    cpu_seconds: 21.2
  - study: realaigym-pendubot/pendubot-fuzzy/v2/cmaes-refine
    trials: 1536
    simulated_periods: 6383009
    cpu_seconds: 23.8
  choices: []
  reproduced: true
  check: the re-run saved the shipped parameters, within 3.2e-14 relative
  measured: 'python scripts/tuned_recheck.py --record-cost --only realaigym-pendubot/pendubot-fuzzy,
    on ac5dcb4 (an AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds:
    each study process''s own'
