# Two studies: a random search of 4096 trials (batches of 256), then CMA-ES (1536 trials,
# generations of 32) in ranges centred on its best, read from its saved file (--base).
# trials and trial_seconds count both; trial_seconds is their wall time (a batched
# study's trials run together), on one core of this machine.
task: realaigym-pendubot-a0
controller: pendubot-fuzzy
study: realaigym-pendubot-a0/pendubot-fuzzy/v1/cmaes-elbow
objectives:
- v1
cost:
- 0.10207960784285341
paper_cost:
- 0.23573876926277326
trials: 5632
trial_seconds: 234.8
simulated_periods: 22727695
cpu_seconds: 44.1
params:
  k1: 0.21718027610195345
  k2: 0.8045494765443573
  k3: 0.669912987895679
  k4: 0.011802167932581374
  mu1: 0.5854145110196711
  mu2: 0.9109390344878214
  lam: 0.01722394992979682
  G: 4.416797849242316
  lqr_q1: 0.001590669776738696
  lqr_q2: 2.7864190373156963
  lqr_dq1: 0.51617582248353
  lqr_dq2: 10.033870180539417
  catch_q1: 0.7560457978664252
  catch_q2: 1.378119421701734
  catch_torque: 10.78974031472951
  handover: 0.17269643751185482
  torque_rate: 0.0
  dither_amplitude: 0.0
  dither_frequency: 20.0
  dither_offset: 0.0
  dither_band: 0.2
command: python scripts/tune.py --task realaigym-pendubot-a0 --controller pendubot-fuzzy --objective v1
  --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover
  --range lam=0:0.2 --range mu2=0.6:1 --range k3=0.5:5 --range G=2:10 --range lqr_q1=0.001:10 --range
  lqr_q2=0.001:10 --range lqr_dq1=0.001:10 --range lqr_dq2=0.001:10 --range catch_q1=0.2:1 --range catch_q2=0.2:1.5
  --range catch_torque=1:12 --range handover=0:0.5 --sampler random --trials 4096 --batch 256 --storage
  runs/realaigym.db --study-name realaigym-pendubot-a0/pendubot-fuzzy/v1/random-elbow && python scripts/tune.py
  --task realaigym-pendubot-a0 --controller pendubot-fuzzy --objective v1 --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover
  --range k1=0.104714:0.418855 --range k2=0.237861:0.951443 --range k3=0.409023:1.63609 --range k4=0.00852097:0.0340839
  --range mu1=0.481456:0.681456 --range mu2=0.854631:1 --range lam=0:0.133585 --range G=0.5:14.2149 --range
  lqr_q1=0.001:0.00222271 --range lqr_q2=1.22132:4.88526 --range lqr_dq1=0.326618:1.30647 --range lqr_dq2=4.91129:19.6452
  --range catch_q1=0.588256:0.786256 --range catch_q2=1.16116:1.45916 --range catch_torque=9.66781:12
  --range handover=0.0745401:0.47454 --base runs/tuned/realaigym-pendubot-a0/pendubot-fuzzy.yaml --sampler
  cmaes --trials 1536 --batch 32 --storage runs/realaigym.db --study-name realaigym-pendubot-a0/pendubot-fuzzy/v1/cmaes-elbow
making_cost:
  simulated_periods: 22727695
  cpu_seconds: 44.1
  search:
    simulated_periods: 22727695
    cpu_seconds: 44.1
  choice:
    simulated_periods: 0
    cpu_seconds: 0
  studies:
  - study: realaigym-pendubot-a0/pendubot-fuzzy/v1/random-elbow
    trials: 4096
    simulated_periods: 16494222
    cpu_seconds: 21.6
  - study: realaigym-pendubot-a0/pendubot-fuzzy/v1/cmaes-elbow
    trials: 1536
    simulated_periods: 6233473
    cpu_seconds: 22.5
  choices: []
  reproduced: true
  check: the re-run saved the shipped parameters, within 0.0e+00 relative
  measured: 'python scripts/tuned_recheck.py --record-cost --only realaigym-pendubot-a0/pendubot-fuzzy,
    on ac5dcb4 (an AMD EPYC with AVX-512, 2 cores, one study at a time); CPU-seconds:
    each study process''s own'
