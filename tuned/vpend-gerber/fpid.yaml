task: vpend-gerber
controller: fpid
study: vpend-gerber/fpid/itae
objectives:
- itae
cost:
- 0.7795982967432226
paper_cost:
- 4.917596947596657
trials: 60
trial_seconds: 14.2
params:
  Emax: 23.75073408307943
  CEAmax: 42.08139381061551
  Tmax: 18.379423530531632
  mf_width: 2.0756297539362536
  Ki: 15.369252696814874
command: python scripts/tune.py --task vpend-gerber --controller fpid --trials 60
