task: realaigym-pendubot
controller: pendubot-fuzzy
objectives:
- v2
- robustness_v2
validation_seed: 1
min_v2: 0.6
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
front:
- study: tradeoff/stage3
  trial: 270
  v2: 0.24739391869926697
  study_robustness_v2: 0.8339682539682539
  study_seed: 32
  params:
    k1: 1.2247541967820554
    k2: 0.5872417498353694
    k3: 0.09926371189068899
    k4: 0.01126819236544348
    mu1: 0.9333063409993688
    mu2: 0.36701808156644833
    lam: 0.6356824657127836
    G: 6.722763099592035
    lqr_q1: 0.08069632860763531
    lqr_q2: 0.013015631184652062
    lqr_dq1: 0.2438371233839752
    lqr_dq2: 0.14227792918412221
    catch_q1: 0.8485294279813071
    catch_q2: 0.9818516743164484
    catch_torque: 6.807632690215744
    handover: 0.05242496815570351
    torque_rate: 0.0
    release_q1: 2.2803032356512265
    release_q2: 2.6929493371841513
    brake_speed: 14.159292328680031
    dither_amplitude: 0.0
    dither_frequency: 20.0
    dither_offset: 0.0
    dither_band: 0.2
  robustness_v2: 0.8226984126984127
  validation: 0.8352380952380952
- study: tradeoff/stage3
  trial: 382
  v2: 0.25718086939985096
  study_robustness_v2: 0.8044444444444443
  study_seed: 32
  params:
    k1: 1.0504705273192936
    k2: 0.5872417498353694
    k3: 0.09926371189068899
    k4: 0.01002935229118045
    mu1: 0.9333063409993688
    mu2: 0.36701808156644833
    lam: 0.5905423105535055
    G: 7.038797087004001
    lqr_q1: 0.08069632860763531
    lqr_q2: 0.013015631184652062
    lqr_dq1: 0.49623628158300415
    lqr_dq2: 0.14227792918412221
    catch_q1: 0.8890153845781628
    catch_q2: 0.9818516743164484
    catch_torque: 11.400938114937864
    handover: 0.08367768243903284
    torque_rate: 0.0
    release_q1: 1.748140468672001
    release_q2: 2.971090195247172
    brake_speed: 14.159292328680031
    dither_amplitude: 0.0
    dither_frequency: 20.0
    dither_offset: 0.0
    dither_band: 0.2
  robustness_v2: 0.811111111111111
  validation: 0.8295238095238094
- study: tradeoff/stage3
  trial: 118
  v2: 0.25795674338566743
  study_robustness_v2: 0.7984126984126985
  study_seed: 32
  params:
    k1: 1.0504705273192936
    k2: 0.6259759175324577
    k3: 0.09926371189068899
    k4: 0.01002935229118045
    mu1: 0.9333063409993688
    mu2: 0.36701808156644833
    lam: 0.5905423105535055
    G: 7.038797087004001
    lqr_q1: 0.060742600979942385
    lqr_q2: 0.013015631184652062
    lqr_dq1: 0.33997368884085283
    lqr_dq2: 0.07522118862860092
    catch_q1: 0.8485294279813071
    catch_q2: 0.9818516743164484
    catch_torque: 11.400938114937864
    handover: 0.08367768243903284
    torque_rate: 0.0
    release_q1: 2.2803032356512265
    release_q2: 1.6783647382364948
    brake_speed: 14.159292328680031
    dither_amplitude: 0.0
    dither_frequency: 20.0
    dither_offset: 0.0
    dither_band: 0.2
  robustness_v2: 0.7904761904761904
  validation: 0.8109523809523809
- study: tradeoff/stage3
  trial: 355
  v2: 0.26571848025105105
  study_robustness_v2: 0.7906349206349206
  study_seed: 32
  params:
    k1: 1.1048056936903308
    k2: 0.5872417498353694
    k3: 0.10683788999013724
    k4: 0.009559872937480193
    mu1: 0.9333063409993688
    mu2: 0.36701808156644833
    lam: 0.6356824657127836
    G: 6.311746288433234
    lqr_q1: 0.07208706615990215
    lqr_q2: 0.013015631184652062
    lqr_dq1: 0.33997368884085283
    lqr_dq2: 0.14227792918412221
    catch_q1: 0.8890153845781628
    catch_q2: 0.8916610612377248
    catch_torque: 11.400938114937864
    handover: 0.05242496815570351
    torque_rate: 0.0
    release_q1: 2.6053219422454656
    release_q2: 2.57933244166005
    brake_speed: 14.159292328680031
    dither_amplitude: 0.0
    dither_frequency: 20.0
    dither_offset: 0.0
    dither_band: 0.2
  robustness_v2: 0.7634920634920634
  validation: 0.8165079365079364
- study: tradeoff/stage4
  trial: 200
  v2: 0.5946754753538712
  study_robustness_v2: 0.7728571428571428
  study_seed: 33
  params:
    k1: 1.2691534988653397
    k2: 0.46092152213413023
    k3: 0.11707488831692514
    k4: 0.01006191917973838
    mu1: 0.8751154043442877
    mu2: 0.3749035301534214
    lam: 0.6546495730558437
    G: 6.103767845232479
    lqr_q1: 0.011627651847152864
    lqr_q2: 0.04247754813663576
    lqr_dq1: 0.49623628158300415
    lqr_dq2: 0.399499515936619
    catch_q1: 0.6067584250997238
    catch_q2: 1.0446534439834587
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
  robustness_v2: 0.7761904761904761
  validation: 0.7761904761904761
- study: tradeoff/stage3
  trial: 40
  v2: 0.6060636824477399
  study_robustness_v2: 0.7626984126984125
  study_seed: 32
  params: &id001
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
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
- study: tradeoff/stage3
  trial: 65
  v2: 0.6060636824477399
  study_robustness_v2: 0.7626984126984125
  study_seed: 32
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
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
- study: tradeoff/stage3
  trial: 125
  v2: 0.6060636824477399
  study_robustness_v2: 0.7626984126984125
  study_seed: 32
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
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
- study: tradeoff/stage3
  trial: 131
  v2: 0.6060636824477399
  study_robustness_v2: 0.7626984126984125
  study_seed: 32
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
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
- study: tradeoff/stage3
  trial: 226
  v2: 0.6060636824477399
  study_robustness_v2: 0.7626984126984125
  study_seed: 32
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
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
- study: tradeoff/stage3
  trial: 297
  v2: 0.6060636824477399
  study_robustness_v2: 0.7626984126984125
  study_seed: 32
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
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
- study: tradeoff/stage4
  trial: 0
  v2: 0.6060636824477399
  study_robustness_v2: 0.7626984126984125
  study_seed: 33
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
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
- study: tradeoff/stage4
  trial: 111
  v2: 0.6097596182072634
  study_robustness_v2: 0.7499999999999999
  study_seed: 33
  params:
    k1: 1.201970283658373
    k2: 0.4508085855565654
    k3: 0.11865170528693864
    k4: 0.009598639647825726
    mu1: 0.871876217480319
    mu2: 0.3929619938067257
    lam: 0.6546495730558437
    G: 6.103767845232479
    lqr_q1: 0.011627651847152864
    lqr_q2: 0.05239482185749088
    lqr_dq1: 0.5142727703058858
    lqr_dq2: 0.41052219345900703
    catch_q1: 0.6255882841308292
    catch_q2: 0.9367783877059388
    catch_torque: 8.230309912772476
    handover: 0.18338668660118343
    torque_rate: 0.0
    release_q1: 1.337700216923141
    release_q2: 3.129590528795176
    brake_speed: 15.333161629744797
    dither_amplitude: 0.0
    dither_frequency: 20.0
    dither_offset: 0.0
    dither_band: 0.2
  robustness_v2: 0.7738095238095238
  validation: 0.7658730158730157
- study: tradeoff/stage4
  trial: 144
  v2: 0.6101771207033202
  study_robustness_v2: 0.7468253968253967
  study_seed: 33
  params:
    k1: 1.248315888148962
    k2: 0.46714022815442857
    k3: 0.117289446370976
    k4: 0.010248647828418745
    mu1: 0.8774251794038246
    mu2: 0.3618662661754574
    lam: 0.624153399469941
    G: 6.263666426458025
    lqr_q1: 0.013391639340384263
    lqr_q2: 0.05719094508149926
    lqr_dq1: 0.5764779180232593
    lqr_dq2: 0.53370714069827
    catch_q1: 0.5954197991707407
    catch_q2: 0.9369087413976517
    catch_torque: 9.21872340470575
    handover: 0.21658861475159502
    torque_rate: 0.0
    release_q1: 1.6747982321989372
    release_q2: 3.006805301639896
    brake_speed: 13.493734329090396
    dither_amplitude: 0.0
    dither_frequency: 20.0
    dither_offset: 0.0
    dither_band: 0.2
  robustness_v2: 0.7706349206349206
  validation: 0.7706349206349206
- study: tradeoff/stage3
  trial: 204
  v2: 0.6281413006808112
  study_robustness_v2: 0.7404761904761904
  study_seed: 32
  params:
    k1: 1.1048056936903308
    k2: 0.6259759175324577
    k3: 0.09926371189068899
    k4: 0.011330119428408766
    mu1: 0.9333063409993688
    mu2: 0.42894092321841404
    lam: 0.5905423105535055
    G: 5.643143869754702
    lqr_q1: 0.009755235752865861
    lqr_q2: 0.013015631184652062
    lqr_dq1: 0.33997368884085283
    lqr_dq2: 0.07522118862860092
    catch_q1: 0.8485294279813071
    catch_q2: 0.9225210413509384
    catch_torque: 8.024094316608863
    handover: 0.08367768243903284
    torque_rate: 0.0
    release_q1: 2.6053219422454656
    release_q2: 2.57933244166005
    brake_speed: 14.577893187331773
    dither_amplitude: 0.0
    dither_frequency: 20.0
    dither_offset: 0.0
    dither_band: 0.2
  robustness_v2: 0.745079365079365
  validation: 0.7642857142857141
- study: tradeoff/stage3
  trial: 283
  v2: 0.6295134197861818
  study_robustness_v2: 0.6039682539682538
  study_seed: 32
  params:
    k1: 1.1048056936903308
    k2: 0.6259759175324577
    k3: 0.10874304246258802
    k4: 0.009559872937480193
    mu1: 0.9333063409993688
    mu2: 0.38269697682009307
    lam: 0.5905423105535055
    G: 5.643143869754702
    lqr_q1: 0.07208706615990215
    lqr_q2: 0.02411456078029193
    lqr_dq1: 0.33997368884085283
    lqr_dq2: 0.14227792918412221
    catch_q1: 0.8485294279813071
    catch_q2: 0.9225210413509384
    catch_torque: 11.400938114937864
    handover: 0.2663939169932283
    torque_rate: 0.0
    release_q1: 2.6053219422454656
    release_q2: 2.57933244166005
    brake_speed: 14.159292328680031
    dither_amplitude: 0.0
    dither_frequency: 20.0
    dither_offset: 0.0
    dither_band: 0.2
  robustness_v2: 0.6277777777777777
  validation: 0.6277777777777777
chosen:
  study: tradeoff/stage3
  trial: 40
  v2: 0.6060636824477399
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
params: *id001
ablation:
- variant: as shipped
  v2: 0.6060636824477399
  robustness_v2: 0.7865079365079365
  validation: 0.7865079365079365
- variant: without release
  v2: 0.6060636824477399
  robustness_v2: 0.7047619047619047
  validation: 0.7126984126984126
- variant: without brake
  v2: 0.6060636824477399
  robustness_v2: 0.6976190476190476
  validation: 0.6976190476190476
- variant: without handover
  v2: 0.4673308638727207
  robustness_v2: 0.7626984126984127
  validation: 0.7706349206349206
commands:
- '# stage 1: the balancing, the catch, the hand-over and the release windows, from the shipped v2 set
  (stopped by Ctrl-C after 540 finished trials of 640)'
- OMP_NUM_THREADS=1 .venv/bin/python scripts/tune.py --task realaigym-pendubot --controller pendubot-fuzzy
  --objectives v2,robustness_v2 --base tuned/realaigym-pendubot/pendubot-fuzzy.yaml --params lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover,release_q1,release_q2
  --range catch_q1=0.1:1 --range catch_q2=0.1:1.5 --range catch_torque=0.5:12 --range handover=0:0.5 --range
  lqr_q1=0.01:1000 --range lqr_q2=0.01:1000 --range lqr_dq1=0.01:1000 --range lqr_dq2=0.01:1000 --range
  release_q1=1:3.14159 --range release_q2=1.5:3.14159 --trials 640 --population 32 --batch 32 --seed 30
  --storage runs/tradeoff/tradeoff.db --study-name tradeoff/stage1 --out runs/tradeoff/stage1 --no-plots
  --json > runs/tradeoff/stage1.json
- '# stage 2: the swing-up too, in ranges about stage 1''s trial 66 (written to tuned/realaigym-pendubot/tradeoff/stage2-base.yaml)'
- OMP_NUM_THREADS=1 .venv/bin/python scripts/tune.py --task realaigym-pendubot --controller pendubot-fuzzy
  --objectives v2,robustness_v2 --base tuned/realaigym-pendubot/tradeoff/stage2-base.yaml --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover,release_q1,release_q2
  --range k1=0.679068:1.13178 --range k2=0.492413:0.820688 --range k3=0.0715538:0.119256 --range k4=0.00727866:0.0121311
  --range G=4.64398:7.73997 --range mu1=0.818558:1 --range mu2=0.301666:0.501666 --range lam=0.497808:0.697808
  --range lqr_q1=0.00177762:0.177762 --range lqr_q2=0.00351552:0.351552 --range lqr_dq1=0.00741925:0.741925
  --range lqr_dq2=0.028374:2.8374 --range catch_q1=0.607007:1 --range catch_q2=0.997724:1.5 --range catch_torque=4:12
  --range handover=0:0.5 --range release_q1=1:3.14159 --range release_q2=1.5:3.14159 --trials 320 --population
  32 --batch 32 --seed 31 --storage runs/tradeoff/tradeoff.db --study-name tradeoff/stage2 --out runs/tradeoff/stage2
  --no-plots --json > runs/tradeoff/stage2.json
- '# stage 3: with the shoulder brake, in ranges about stage 2''s trial 131 with brake_speed 15 (tuned/realaigym-pendubot/tradeoff/stage3-base.yaml)'
- OMP_NUM_THREADS=1 .venv/bin/python scripts/tune.py --task realaigym-pendubot --controller pendubot-fuzzy
  --objectives v2,robustness_v2 --base tuned/realaigym-pendubot/tradeoff/stage3-base.yaml --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover,release_q1,release_q2,brake_speed
  --range k1=0.927848:1.25532 --range k2=0.471037:0.637285 --range k3=0.0936581:0.126714 --range k4=0.00916084:0.0123941
  --range G=5.36498:7.25851 --range mu1=0.819037:0.939037 --range mu2=0.327124:0.447124 --range lam=0.580722:0.700722
  --range lqr_q1=0.00920518:0.0828466 --range lqr_q2=0.00841605:0.0757444 --range lqr_dq1=0.115026:1.03524
  --range lqr_dq2=0.070534:0.634806 --range catch_q1=0.596869:0.896869 --range catch_q2=0.854283:1.25428
  --range catch_torque=6:12 --range handover=0.05:0.4 --range release_q1=1:3.14159 --range release_q2=1.5:3.14159
  --range brake_speed=12:25 --trials 384 --population 32 --batch 32 --seed 32 --storage runs/tradeoff/tradeoff.db
  --study-name tradeoff/stage3 --out runs/tradeoff/stage3 --no-plots --json > runs/tradeoff/stage3.json
- '# stage 4: narrow ranges about stage 3''s trial 40 (tuned/realaigym-pendubot/tradeoff/stage4-base.yaml)'
- OMP_NUM_THREADS=1 .venv/bin/python scripts/tune.py --task realaigym-pendubot --controller pendubot-fuzzy
  --objectives v2,robustness_v2 --base tuned/realaigym-pendubot/tradeoff/stage4-base.yaml --params k1,k2,k3,k4,mu1,mu2,lam,G,lqr_q1,lqr_q2,lqr_dq1,lqr_dq2,catch_q1,catch_q2,catch_torque,handover,release_q1,release_q2,brake_speed
  --range k1=1.1859:1.31073 --range k2=0.44866:0.495888 --range k3=0.111221:0.122929 --range k4=0.00928331:0.0102605
  --range G=5.84067:6.45547 --range mu1=0.855115:0.895115 --range mu2=0.354904:0.394904 --range lam=0.618639:0.658639
  --range lqr_q1=0.00775177:0.0174415 --range lqr_q2=0.0349299:0.0785922 --range lqr_dq1=0.330824:0.744354
  --range lqr_dq2=0.266333:0.599249 --range catch_q1=0.572561:0.672561 --range catch_q2=0.929372:1.06937
  --range catch_torque=7.33298:9.33298 --range handover=0.166589:0.266589 --range release_q1=1.1112:1.7112
  --range release_q2=2.67109:3.14159 --range brake_speed=11.7523:17.7523 --trials 224 --population 32
  --batch 32 --seed 33 --storage runs/tradeoff/tradeoff.db --study-name tradeoff/stage4 --out runs/tradeoff/stage4
  --no-plots --json > runs/tradeoff/stage4.json
- '# the record, the choice and the ablation'
- python scripts/realaigym_tradeoff.py --storage sqlite:///runs/tradeoff/tradeoff.db --study tradeoff/stage1
  --study tradeoff/stage2 --study tradeoff/stage3 --study tradeoff/stage4 --min-v2 0.60 --commands runs/tradeoff/commands.txt
