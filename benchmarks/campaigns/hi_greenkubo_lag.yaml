name: hi_greenkubo_lag
description: 'Issue 21 item 4, the Green-Kubo kappa_B with HI measured instead of modelled: the 86 hi_greenkubo runs are 20 tau long with lags to 2 tau, and their tail model holds 64-72 % of the integral.
  Two things the existing runs show (tenth sitting): each run''s autocorrelation subtracts its own mean, which biases every lag by -2I/T (T = 20 tau), and the between-run variance of the run means (the
  Helfand form, T Var/2) gives I = 1.6-2.5 at phi 0.3 where the tail model says 3.8. This plan measures the curve itself to lag 8 in runs 4x longer (T = 80 tau, bias 4x smaller): phi 0.3, N 125, the thesis
  step 2e-3 (the step does not matter, hi_greenkubo_step), 12 seeds s1800-s1811. Cost from hi_greenkubo_step''s thesis-step runs: 155-223 CPU s per 10000 steps, so 720 s per job, +10 %. Two runners may
  take disjoint --only sets (campaign.py re-reads the ledger before each write).'
jobs:
- id: asd_gklag_phi0.3_N125_s1800_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1800'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1800_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1800_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1801_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1801'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1801_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1801_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1802_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1802'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1802_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1802_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1803_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1803'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1803_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1803_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1804_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1804'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1804_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1804_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1805_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1805'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1805_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1805_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1806_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1806'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1806_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1806_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1807_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1807'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1807_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1807_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1808_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1808'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1808_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1808_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1809_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1809'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1809_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1809_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1810_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1810'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1810_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1810_dt0.002.json'
  estimate_cpu_s: 790
- id: asd_gklag_phi0.3_N125_s1811_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '125'
  - --steps
  - '40000'
  - --dt
  - 2e-3
  - --seed
  - '1811'
  - --blocks
  - '4'
  - --max-lag-tau
  - '8'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1811_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo_lag/asd_gklag_phi0.3_N125_s1811_dt0.002.json'
  estimate_cpu_s: 790
