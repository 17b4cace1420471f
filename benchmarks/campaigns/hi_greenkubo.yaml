name: hi_greenkubo
description: 'Issue 21 item 4/5: Green-Kubo kappa_B with HI (thesis Table 5.7) from ASDB-nf with the scalable Brownian step (--factor krylov), N = 125, phi = 0.1, 0.2, 0.3, 0.4, dt = 1e-3 (a^2/2D), 20000
  steps (tau = 20) per job, 4 blocks, lags to tau = 2, the scaled pressure autocorrelation kept (--correlation) so benchmarks/hi_greenkubo_analysis.py pools the runs and refits the tail. Seeds are the independent
  unit (the error is their scatter). Order: one seed at every phi, then the next. Cost per step measured at phi 0.3 / 0.4 (0.017 / 0.024 CPU s, pilots of 5000 / 2000 steps; 0.1 / 0.2 scaled), 15 % margin.
  Pilot error: kappa_B(0.3) = 1.25 +- 0.53 from tau = 5 with the fixed-timescale tail, so tau = 80 per phi (4 jobs) gives about +-0.13 (9 %); Table 5.7: 1.448 +- 0.006. Finite size: two N = 343 runs at
  phi 0.3 after the N = 125 seeds (moved last once the first runs showed per-run errors of 15-50 %, which two runs cannot resolve a finite-size effect against) (cost scaled from the lattice krylov step,
  N^0.9: 0.043 CPU s per step), since the pressure''s slow t^-3/2 decay is cut off by the periodic cell (thesis section 5.4.2). Step: the first runs relax more slowly than Table 5.5 at phi 0.3-0.4 (tau_kappa(1)
  +50 %); the thesis''s ASDB-nf step was 1e-3 b^2/D = 2e-3 a^2/2D, twice the default, so two runs at dt = 2e-3 (tau = 20, 10000 steps) at phi 0.3 and 0.4 follow the second seed block. Extension (sixth sitting),
  planned from the measured per-run scatter: at the thesis step kappa_B(s=1) at phi 0.3 is 1.93 +- 0.26 from 2 runs (per run +-0.37, 19 %) against Table 5.7''s 1.448, so four more dt = 2e-3 seeds at 0.3
  and at 0.4 (6 each: about +-8 %, 190-250 CPU s per run measured) settle whether the step accounts for the default step''s +3.1 sigma; two at 0.1 and 0.2 show the step effect in the dilute range (90-155
  CPU s). Then seed blocks 4-5 at the default step (seed 1250 + 1000*phi + block; 140-530 CPU s per run measured), then the two N = 343 runs. Estimates are the measured CPU s plus 10 %. Extension (seventh
  sitting): the step is decided for the thesis step (dt = 2e-3 a^2/2D, the thesis ASDB-nf step; at phi 0.3 it gives 1.10x Table 5.7 (+0.8 sigma), the default step 1.93x (+4.7 sigma)), so more dt = 2e-3
  seeds, sized from the measured per-run scatter at that step (phi 0.3: 11 % from 6 runs, phi 0.4: 23 % from 6): totals of 6, 6, 12, 18 runs at phi 0.1, 0.2, 0.3, 0.4 (about +-6 % at 0.3, +-13 % at 0.4),
  round robin over phi so a partial plan stays balanced; estimates are the measured CPU s (85-270 s per run) plus 10 %. 26 jobs, 5740 CPU s. (The six default-step seeds at phi 0.3 added next moved to hi_greenkubo_step.yaml,
  run beside this plan.)'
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
- id: asd_gk_phi0.3_N125_s1612_dt0.002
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
  - '1612'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1612_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1612_dt0.002.json'
  estimate_cpu_s: 215
- id: asd_gk_phi0.4_N125_s1712_dt0.002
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
  - '1712'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1712_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1712_dt0.002.json'
  estimate_cpu_s: 280
- id: asd_gk_phi0.3_N125_s1613_dt0.002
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
  - '1613'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1613_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1613_dt0.002.json'
  estimate_cpu_s: 215
- id: asd_gk_phi0.4_N125_s1713_dt0.002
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
  - '1713'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1713_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1713_dt0.002.json'
  estimate_cpu_s: 280
- id: asd_gk_phi0.3_N125_s1614_dt0.002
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
  - '1614'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1614_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1614_dt0.002.json'
  estimate_cpu_s: 215
- id: asd_gk_phi0.4_N125_s1714_dt0.002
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
  - '1714'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1714_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1714_dt0.002.json'
  estimate_cpu_s: 280
- id: asd_gk_phi0.3_N125_s1615_dt0.002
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
  - '1615'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1615_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1615_dt0.002.json'
  estimate_cpu_s: 215
- id: asd_gk_phi0.4_N125_s1715_dt0.002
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
  - '1715'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1715_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1715_dt0.002.json'
  estimate_cpu_s: 280
- id: asd_gk_phi0.1_N125_s1410_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1410'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1410_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1410_dt0.002.json'
  estimate_cpu_s: 90
- id: asd_gk_phi0.2_N125_s1510_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1510'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1510_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1510_dt0.002.json'
  estimate_cpu_s: 155
- id: asd_gk_phi0.1_N125_s1411_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1411'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1411_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1411_dt0.002.json'
  estimate_cpu_s: 90
- id: asd_gk_phi0.2_N125_s1511_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1511'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1511_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1511_dt0.002.json'
  estimate_cpu_s: 155
- id: asd_gk_phi0.1_N125_s1354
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
  - '1354'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1354.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1354.json'
  estimate_cpu_s: 175
- id: asd_gk_phi0.2_N125_s1454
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
  - '1454'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1454.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1454.json'
  estimate_cpu_s: 310
- id: asd_gk_phi0.3_N125_s1554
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
  - '1554'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1554.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1554.json'
  estimate_cpu_s: 410
- id: asd_gk_phi0.4_N125_s1654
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
  - '1654'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1654.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1654.json'
  estimate_cpu_s: 580
- id: asd_gk_phi0.1_N125_s1355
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
  - '1355'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1355.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1355.json'
  estimate_cpu_s: 175
- id: asd_gk_phi0.2_N125_s1455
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
  - '1455'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1455.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1455.json'
  estimate_cpu_s: 310
- id: asd_gk_phi0.3_N125_s1555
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
  - '1555'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1555.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1555.json'
  estimate_cpu_s: 410
- id: asd_gk_phi0.4_N125_s1655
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
  - '1655'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1655.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1655.json'
  estimate_cpu_s: 580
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
- id: asd_gk_phi0.1_N125_s1412_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1412'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1412_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1412_dt0.002.json'
  estimate_cpu_s: 95
- id: asd_gk_phi0.2_N125_s1512_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1512'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1512_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1512_dt0.002.json'
  estimate_cpu_s: 140
- id: asd_gk_phi0.3_N125_s1616_dt0.002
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
  - '1616'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1616_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1616_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.4_N125_s1716_dt0.002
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
  - '1716'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1716_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1716_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.1_N125_s1413_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1413'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1413_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1413_dt0.002.json'
  estimate_cpu_s: 95
- id: asd_gk_phi0.2_N125_s1513_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1513'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1513_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1513_dt0.002.json'
  estimate_cpu_s: 140
- id: asd_gk_phi0.3_N125_s1617_dt0.002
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
  - '1617'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1617_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1617_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.4_N125_s1717_dt0.002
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
  - '1717'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1717_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1717_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.1_N125_s1414_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1414'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1414_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1414_dt0.002.json'
  estimate_cpu_s: 95
- id: asd_gk_phi0.2_N125_s1514_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1514'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1514_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1514_dt0.002.json'
  estimate_cpu_s: 140
- id: asd_gk_phi0.3_N125_s1618_dt0.002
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
  - '1618'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1618_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1618_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.4_N125_s1718_dt0.002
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
  - '1718'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1718_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1718_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.1_N125_s1415_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1415'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1415_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.1_N125_s1415_dt0.002.json'
  estimate_cpu_s: 95
- id: asd_gk_phi0.2_N125_s1515_dt0.002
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
  - '10000'
  - --dt
  - 2e-3
  - --seed
  - '1515'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1515_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.2_N125_s1515_dt0.002.json'
  estimate_cpu_s: 140
- id: asd_gk_phi0.3_N125_s1619_dt0.002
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
  - '1619'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1619_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1619_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.4_N125_s1719_dt0.002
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
  - '1719'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1719_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1719_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.3_N125_s1620_dt0.002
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
  - '1620'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1620_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1620_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.4_N125_s1720_dt0.002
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
  - '1720'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1720_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1720_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.3_N125_s1621_dt0.002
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
  - '1621'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1621_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1621_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.4_N125_s1721_dt0.002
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
  - '1721'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1721_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1721_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.4_N125_s1722_dt0.002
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
  - '1722'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1722_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1722_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.4_N125_s1723_dt0.002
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
  - '1723'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1723_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1723_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.4_N125_s1724_dt0.002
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
  - '1724'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1724_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1724_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.4_N125_s1725_dt0.002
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
  - '1725'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1725_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1725_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.4_N125_s1726_dt0.002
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
  - '1726'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1726_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1726_dt0.002.json'
  estimate_cpu_s: 290
- id: asd_gk_phi0.4_N125_s1727_dt0.002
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
  - '1727'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1727_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.4_N125_s1727_dt0.002.json'
  estimate_cpu_s: 290
