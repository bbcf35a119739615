task: vpend-step
controller: adaptive
study: vpend-step/adaptive/itae
objectives:
- itae
cost:
- 0.26738183293540446
paper_cost:
- 0.766257274366928
trials: 60
trial_seconds: 17.8
params:
  lambda_: 0.3814751565482042
  gamma: 0.4194497126451406
  sse_range: 2.9144033042470068
  max_dD: 0.4361825525331655
  theta: 0.7020354335173298
  phi: 0.4194475086597551
  d_limit: 16.966154531688947
  Emax: 56.757921439166545
  CEAmax: 75.81855902223094
  Tmax: 17.78468382273619
command: python scripts/tune.py --task vpend-step --controller adaptive --trials 60
