task: realaigym-pendubot
controller: pendubot-fuzzy
source: tradeoff/stage3 trial 40, chosen in record.yaml
v2: 0.6060636824477399
robustness_v2: 0.7865079365079365
validation: 0.7865079365079365
params:
  k1: 1.248315888148962
  k2: 0.47227414473766716
  k3: 0.11707488831692514
  k4: 0.009771902528389702
  mu1: 0.8751154043442877
  mu2: 0.3749035301534214
  lam: 0.6386392338250635
  G: 6.148069637963454
  lqr_q1: 0.011627651847152864
  lqr_q2: 0.05239482185749088
  lqr_dq1: 0.49623628158300415
  lqr_dq2: 0.399499515936619
  catch_q1: 0.6225607545711443
  catch_q2: 0.9993718402038587
  catch_torque: 8.332982884945022
  handover: 0.21658861475159502
  torque_rate: 0.0
  release_q1: 1.41120293600599
  release_q2: 2.971090195247172
  brake_speed: 14.752302477109087
  dither_amplitude: 0.0
  dither_frequency: 20.0
  dither_offset: 0.0
  dither_band: 0.2
making_cost:
  simulated_periods: 5108273196
  cpu_seconds: 3844.4
  search:
    simulated_periods: 5050761756
    cpu_seconds: 3813.6
  choice:
    simulated_periods: 57511440
    cpu_seconds: 30.8
  studies:
  - study: tradeoff/stage1
    trials: 594
    simulated_periods: 1783767813
    cpu_seconds: 1435.8
  - study: tradeoff/stage2
    trials: 390
    simulated_periods: 1078647913
    cpu_seconds: 962.0
  - study: tradeoff/stage3
    trials: 384
    simulated_periods: 1381846554
    cpu_seconds: 917.4
  - study: tradeoff/stage4
    trials: 224
    simulated_periods: 806499476
    cpu_seconds: 498.4
  measured: the studies' own trials as they ran (their recorded periods and CPU-seconds)
commands:
- '# stage 1: the balancing, the catch, the hand-over and the release windows, from
  the shipped v2 set (stopped by Ctrl-C after 540 finished trials of 640)'
- OMP_NUM_THREADS=1 .venv/bin/python scripts/tune.py --task realaigym-pendubot --controller
  pendubot-fuzzy --objectives v2,robustness_v2 --base tuned/realaigym-pendubot/pendubot-fuzzy.yaml
  --params lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover,release_q1,release_q2
  --range catch_q1=0.1:1 --range catch_q2=0.1:1.5 --range catch_torque=0.5:12 --range
  handover=0:0.5 --range lqr_q1=0.01:1000 --range lqr_q2=0.01:1000 --range lqr_dq1=0.01:1000
  --range lqr_dq2=0.01:1000 --range release_q1=1:3.14159 --range release_q2=1.5:3.14159
  --trials 640 --population 32 --batch 32 --seed 30 --storage runs/tradeoff/tradeoff.db
  --study-name tradeoff/stage1 --out runs/tradeoff/stage1 --no-plots --json > runs/tradeoff/stage1.json
- '# stage 2: the swing-up too, in ranges about stage 1''s trial 66 (written to tuned/realaigym-pendubot/tradeoff/stage2-base.yaml)'
- OMP_NUM_THREADS=1 .venv/bin/python scripts/tune.py --task realaigym-pendubot --controller
  pendubot-fuzzy --objectives v2,robustness_v2 --base tuned/realaigym-pendubot/tradeoff/stage2-base.yaml
  --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover,release_q1,release_q2
  --range k1=0.679068:1.13178 --range k2=0.492413:0.820688 --range k3=0.0715538:0.119256
  --range k4=0.00727866:0.0121311 --range G=4.64398:7.73997 --range mu1=0.818558:1
  --range mu2=0.301666:0.501666 --range lam=0.497808:0.697808 --range lqr_q1=0.00177762:0.177762
  --range lqr_q2=0.00351552:0.351552 --range lqr_dq1=0.00741925:0.741925 --range lqr_dq2=0.028374:2.8374
  --range catch_q1=0.607007:1 --range catch_q2=0.997724:1.5 --range catch_torque=4:12
  --range handover=0:0.5 --range release_q1=1:3.14159 --range release_q2=1.5:3.14159
  --trials 320 --population 32 --batch 32 --seed 31 --storage runs/tradeoff/tradeoff.db
  --study-name tradeoff/stage2 --out runs/tradeoff/stage2 --no-plots --json > runs/tradeoff/stage2.json
- '# stage 3: with the shoulder brake, in ranges about stage 2''s trial 131 with brake_speed
  15 (tuned/realaigym-pendubot/tradeoff/stage3-base.yaml)'
- OMP_NUM_THREADS=1 .venv/bin/python scripts/tune.py --task realaigym-pendubot --controller
  pendubot-fuzzy --objectives v2,robustness_v2 --base tuned/realaigym-pendubot/tradeoff/stage3-base.yaml
  --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover,release_q1,release_q2,brake_speed
  --range k1=0.927848:1.25532 --range k2=0.471037:0.637285 --range k3=0.0936581:0.126714
  --range k4=0.00916084:0.0123941 --range G=5.36498:7.25851 --range mu1=0.819037:0.939037
  --range mu2=0.327124:0.447124 --range lam=0.580722:0.700722 --range lqr_q1=0.00920518:0.0828466
  --range lqr_q2=0.00841605:0.0757444 --range lqr_dq1=0.115026:1.03524 --range lqr_dq2=0.070534:0.634806
  --range catch_q1=0.596869:0.896869 --range catch_q2=0.854283:1.25428 --range catch_torque=6:12
  --range handover=0.05:0.4 --range release_q1=1:3.14159 --range release_q2=1.5:3.14159
  --range brake_speed=12:25 --trials 384 --population 32 --batch 32 --seed 32 --storage
  runs/tradeoff/tradeoff.db --study-name tradeoff/stage3 --out runs/tradeoff/stage3
  --no-plots --json > runs/tradeoff/stage3.json
- '# stage 4: narrow ranges about stage 3''s trial 40 (tuned/realaigym-pendubot/tradeoff/stage4-base.yaml)'
- OMP_NUM_THREADS=1 .venv/bin/python scripts/tune.py --task realaigym-pendubot --controller
  pendubot-fuzzy --objectives v2,robustness_v2 --base tuned/realaigym-pendubot/tradeoff/stage4-base.yaml
  --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover,release_q1,release_q2,brake_speed
  --range k1=1.1859:1.31073 --range k2=0.44866:0.495888 --range k3=0.111221:0.122929
  --range k4=0.00928331:0.0102605 --range G=5.84067:6.45547 --range mu1=0.855115:0.895115
  --range mu2=0.354904:0.394904 --range lam=0.618639:0.658639 --range lqr_q1=0.00775177:0.0174415
  --range lqr_q2=0.0349299:0.0785922 --range lqr_dq1=0.330824:0.744354 --range lqr_dq2=0.266333:0.599249
  --range catch_q1=0.572561:0.672561 --range catch_q2=0.929372:1.06937 --range catch_torque=7.33298:9.33298
  --range handover=0.166589:0.266589 --range release_q1=1.1112:1.7112 --range release_q2=2.67109:3.14159
  --range brake_speed=11.7523:17.7523 --trials 224 --population 32 --batch 32 --seed
  33 --storage runs/tradeoff/tradeoff.db --study-name tradeoff/stage4 --out runs/tradeoff/stage4
  --no-plots --json > runs/tradeoff/stage4.json
- '# the record, the choice and the ablation'
- python scripts/realaigym_tradeoff.py --storage sqlite:///runs/tradeoff/tradeoff.db
  --study tradeoff/stage1 --study tradeoff/stage2 --study tradeoff/stage3 --study
  tradeoff/stage4 --min-v2 0.60 --commands runs/tradeoff/commands.txt
