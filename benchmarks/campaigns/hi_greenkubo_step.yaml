name: hi_greenkubo_step
description: 'Issue 21 item 4/5, the step question of hi_greenkubo at phi 0.3, where its two steps disagree by 3.5 sigma after 6 runs each (kappa_B 2.80 +- 0.29 at the default dt 1e-3, 1.59 +- 0.18 at the
  thesis dt 2e-3; Table 5.7 1.448 +- 0.006). Six more default-step seeds (s1556-1561, 333-390 CPU s measured, +10 %) and four more thesis-step seeds (s1622-1625, 185-205 CPU s, +10 %), alternating, so that
  both steps reach 12 and 16 runs at phi 0.3 (about +-10 % each from the measured per-run scatter). Same commands and output folder as hi_greenkubo (benchmarks/hi_greenkubo_analysis.py pools them); a separate
  plan so that it runs beside that one on the second core. Extension (seventh sitting, after the first 10): the steps agree at phi 0.3 (p 0.53), so the runs pool: 28 give +-11 %; eight more thesis-step
  seeds (s1626-1633, 155-175 CPU s measured, +10 %) bring the pooled phi 0.3 value to about +-10 %.'
jobs:
- id: asd_gk_phi0.3_N125_s1556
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
  - '1556'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1556.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1556.json'
  estimate_cpu_s: 410
- id: asd_gk_phi0.3_N125_s1622_dt0.002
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
  - '1622'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1622_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1622_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.3_N125_s1557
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
  - '1557'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1557.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1557.json'
  estimate_cpu_s: 410
- id: asd_gk_phi0.3_N125_s1623_dt0.002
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
  - '1623'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1623_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1623_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.3_N125_s1558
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
  - '1558'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1558.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1558.json'
  estimate_cpu_s: 410
- id: asd_gk_phi0.3_N125_s1624_dt0.002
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
  - '1624'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1624_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1624_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.3_N125_s1559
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
  - '1559'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1559.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1559.json'
  estimate_cpu_s: 410
- id: asd_gk_phi0.3_N125_s1625_dt0.002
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
  - '1625'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1625_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1625_dt0.002.json'
  estimate_cpu_s: 220
- id: asd_gk_phi0.3_N125_s1560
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
  - '1560'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1560.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1560.json'
  estimate_cpu_s: 410
- id: asd_gk_phi0.3_N125_s1561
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
  - '1561'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1561.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1561.json'
  estimate_cpu_s: 410
- id: asd_gk_phi0.3_N125_s1626_dt0.002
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
  - '1626'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1626_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1626_dt0.002.json'
  estimate_cpu_s: 195
- id: asd_gk_phi0.3_N125_s1627_dt0.002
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
  - '1627'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1627_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1627_dt0.002.json'
  estimate_cpu_s: 195
- id: asd_gk_phi0.3_N125_s1628_dt0.002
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
  - '1628'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1628_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1628_dt0.002.json'
  estimate_cpu_s: 195
- id: asd_gk_phi0.3_N125_s1629_dt0.002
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
  - '1629'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1629_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1629_dt0.002.json'
  estimate_cpu_s: 195
- id: asd_gk_phi0.3_N125_s1630_dt0.002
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
  - '1630'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1630_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1630_dt0.002.json'
  estimate_cpu_s: 195
- id: asd_gk_phi0.3_N125_s1631_dt0.002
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
  - '1631'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1631_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1631_dt0.002.json'
  estimate_cpu_s: 195
- id: asd_gk_phi0.3_N125_s1632_dt0.002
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
  - '1632'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1632_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1632_dt0.002.json'
  estimate_cpu_s: 195
- id: asd_gk_phi0.3_N125_s1633_dt0.002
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
  - '1633'
  - --blocks
  - '4'
  - --max-lag-tau
  - '2'
  - --factor
  - krylov
  - --correlation
  - --no-progress
  - --out
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1633_dt0.002.json'
  outputs:
  - '{results}/hi_greenkubo/asd_gk_phi0.3_N125_s1633_dt0.002.json'
  estimate_cpu_s: 195
