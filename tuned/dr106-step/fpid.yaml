task: dr106-step
controller: fpid
study: dr106-step/fpid/itae/Emax_1+Emax_2+Emax_3+CEAmax_1+CEAmax_2+CEAmax_3+Tmax_1+Tmax_2+Tmax_3+Ki_2+Ki_3/s.t.
  overshoot<=5
objectives:
- itae
cost:
- 1.4828506367005936
paper_cost:
- 4.429793776203944
trials: 300
params:
  Emax_1: 58.71724610352841
  Emax_2: 50.95620868916658
  Emax_3: 64.6429955318816
  CEAmax_1: 73.51594245354475
  CEAmax_2: 87.87024958771767
  CEAmax_3: 85.70414266340407
  Tmax_1: 442.41581795200113
  Tmax_2: 492.55721580053296
  Tmax_3: 141.88757643831116
  mf_width: 2.0
  Ki_1: 0.0
  Ki_2: 4.783351613517552
  Ki_3: 6.829736995256101
trial_seconds: 105.9
command: python scripts/tune.py --task dr106-step --controller fpid --params Emax_1,Emax_2,Emax_3,CEAmax_1,CEAmax_2,CEAmax_3,Tmax_1,Tmax_2,Tmax_3,Ki_2,Ki_3
  --constraint "overshoot<=5" --trials 300
