name: hi_greenkubo
description: 'Issue 21 item 4/5: Green-Kubo kappa_B with HI (thesis Table 5.7) from ASDB-nf with the scalable Brownian step (--factor krylov), N = 125, phi = 0.1, 0.2, 0.3, 0.4, dt = 1e-3 (a^2/2D), 20000
  steps (tau = 20) per job, 4 blocks, lags to tau = 2, the scaled pressure autocorrelation kept (--correlation) so benchmarks/hi_greenkubo_analysis.py pools the runs and refits the tail. Seeds are the independent
  unit (the error is their scatter). Order: one seed at every phi, then the next. Cost per step measured at phi 0.3 / 0.4 (0.017 / 0.024 CPU s, pilots of 5000 / 2000 steps; 0.1 / 0.2 scaled), 15 % margin.
  Pilot error: kappa_B(0.3) = 1.25 +- 0.53 from tau = 5 with the fixed-timescale tail, so tau = 80 per phi (4 jobs) gives about +-0.13 (9 %); Table 5.7: 1.448 +- 0.006. Finite size: two N = 343 runs at
  phi 0.3 after the N = 125 seeds (moved last once the first runs showed per-run errors of 15-50 %, which two runs cannot resolve a finite-size effect against) (cost scaled from the lattice krylov step,
  N^0.9: 0.043 CPU s per step), since the pressure''s slow t^-3/2 decay is cut off by the periodic cell (thesis section 5.4.2). Step: the first runs relax more slowly than Table 5.5 at phi 0.3-0.4 (tau_kappa(1)
  +50 %); the thesis''s ASDB-nf step was 1e-3 b^2/D = 2e-3 a^2/2D, twice the default, so two runs at dt = 2e-3 (tau = 20, 10000 steps) at phi 0.3 and 0.4 follow the second seed block.'
jobs:
- id: asd_gk_phi0.1_N125_s1350
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.1'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1350'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1350.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1350.json'
  estimate_cpu_s: 276
- id: asd_gk_phi0.2_N125_s1450
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.2'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1450'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1450.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1450.json'
  estimate_cpu_s: 322
- id: asd_gk_phi0.3_N125_s1550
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
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1550'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1550.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1550.json'
  estimate_cpu_s: 391
- id: asd_gk_phi0.4_N125_s1650
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.4'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1650'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1650.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1650.json'
  estimate_cpu_s: 552
- id: asd_gk_phi0.1_N125_s1351
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.1'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1351'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1351.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1351.json'
  estimate_cpu_s: 276
- id: asd_gk_phi0.2_N125_s1451
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.2'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1451'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1451.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1451.json'
  estimate_cpu_s: 322
- id: asd_gk_phi0.3_N125_s1551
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
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1551'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1551.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1551.json'
  estimate_cpu_s: 391
- id: asd_gk_phi0.4_N125_s1651
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.4'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1651'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1651.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1651.json'
  estimate_cpu_s: 552
- id: asd_gk_phi0.3_N125_s1610_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1610'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1610_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1610_dt0.002.json'
  estimate_cpu_s: 196
- id: asd_gk_phi0.3_N125_s1611_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1611'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1611_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1611_dt0.002.json'
  estimate_cpu_s: 196
- id: asd_gk_phi0.4_N125_s1710_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.4'
  - --n
  - '125'
  - --steps
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1710'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1710_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1710_dt0.002.json'
  estimate_cpu_s: 276
- id: asd_gk_phi0.4_N125_s1711_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.4'
  - --n
  - '125'
  - --steps
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1711'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1711_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1711_dt0.002.json'
  estimate_cpu_s: 276
- id: asd_gk_phi0.1_N125_s1352
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.1'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1352'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1352.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1352.json'
  estimate_cpu_s: 276
- id: asd_gk_phi0.2_N125_s1452
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.2'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1452'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1452.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1452.json'
  estimate_cpu_s: 322
- id: asd_gk_phi0.3_N125_s1552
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
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1552'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1552.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1552.json'
  estimate_cpu_s: 391
- id: asd_gk_phi0.4_N125_s1652
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.4'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1652'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1652.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1652.json'
  estimate_cpu_s: 552
- id: asd_gk_phi0.1_N125_s1353
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.1'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1353'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1353.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1353.json'
  estimate_cpu_s: 276
- id: asd_gk_phi0.2_N125_s1453
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.2'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1453'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1453.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1453.json'
  estimate_cpu_s: 322
- id: asd_gk_phi0.3_N125_s1553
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
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1553'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1553.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1553.json'
  estimate_cpu_s: 391
- id: asd_gk_phi0.4_N125_s1653
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.4'
  - --n
  - '125'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '1653'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1653.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1653.json'
  estimate_cpu_s: 552
- id: asd_gk_phi0.3_N343_s3430
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '343'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '3430'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N343_s3430.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N343_s3430.json'
  estimate_cpu_s: 989
- id: asd_gk_phi0.3_N343_s3431
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - equilibrium
  - --phi
  - '0.3'
  - --n
  - '343'
  - --steps
  - '20000'
  - --dt
  - 1e-3
  - --seed
  - '3431'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N343_s3431.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N343_s3431.json'
  estimate_cpu_s: 989
