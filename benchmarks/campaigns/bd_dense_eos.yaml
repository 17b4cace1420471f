name: bd_dense_eos
description: 'Issue 20/21 cake question: the bd_jamming realisations at Pe -1e-4 (N = 500, 3 of them) sit +1.30 +- 0.19 % above BMCSL at phi 0.52-0.56 where the expected linear viscous excess is 0.2 %,
  so either the dense-fluid excess depends strongly on the rate, or BMCSL is about 1 % low for the S = 0.1 fluid there (simulated metastable hard-sphere pressures rise faster than analytic EOS above freezing:
  Speedy, J. Phys. Condens. Matter 9, 8591 (1997); Kolafa, Labik & Malijevsky, PCCP 6, 2335 (2004)). Equilibrium BD of the same mixture (uniform diameters, S = 0.1) at phi 0.52, 0.54, 0.56: one dense state
  equilibrated 50 tau at dt 2e-4 (the alpha relaxation there is ~10-30 tau), then tau = 40 at each of dt 5e-5, 1e-4, 2e-4, 5e-4 (10 blocks), N = 1000. Gives Pi0(dt -> 0) by the sqrt(dt) extrapolation against
  BMCSL, and at dt 2e-4 (the compression runs'' step below Z = 21) the equilibrium value at the compression runs'' own bias. Error aimed at: 0.15 % per dt point at Z ~ 15-20 (bd_poly_pressure at N = 500,
  tau = 8 gave 0.55 %; x 2 in N, x 5 in tau). Estimate: 1.5e9 particle-steps at ~5e6 per CPU s plus the equilibration, 420 CPU s per phi. Extension (seventh sitting): each EOS node rests on one equilibrium
  state, so a second independent state per phi (seeds 2310-2312, same protocol), in bd_dense_eos_repeat/ so the committed nodes stay the first states until the analysis pools both; estimates the measured
  504-617 CPU s plus 10 %.'
jobs:
- id: eos_s0.1_phi0.52_N1000
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_dense_eos && {python} benchmarks/bd_poly_pressure.py --s 0.1 --phi 0.52 --n 1000 --tau 40 --dt 5e-5 1e-4 2e-4 5e-4 --equilibrate-tau 50 --blocks 10 --seed 2300 --json {results}/bd_dense_eos/eos_s0.1_phi0.52_N1000.json.tmp
    && mv {results}/bd_dense_eos/eos_s0.1_phi0.52_N1000.json.tmp {results}/bd_dense_eos/eos_s0.1_phi0.52_N1000.json
  outputs:
  - '{results}/bd_dense_eos/eos_s0.1_phi0.52_N1000.json'
  estimate_cpu_s: 420
- id: eos_s0.1_phi0.54_N1000
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_dense_eos && {python} benchmarks/bd_poly_pressure.py --s 0.1 --phi 0.54 --n 1000 --tau 40 --dt 5e-5 1e-4 2e-4 5e-4 --equilibrate-tau 50 --blocks 10 --seed 2301 --json {results}/bd_dense_eos/eos_s0.1_phi0.54_N1000.json.tmp
    && mv {results}/bd_dense_eos/eos_s0.1_phi0.54_N1000.json.tmp {results}/bd_dense_eos/eos_s0.1_phi0.54_N1000.json
  outputs:
  - '{results}/bd_dense_eos/eos_s0.1_phi0.54_N1000.json'
  estimate_cpu_s: 420
- id: eos_s0.1_phi0.56_N1000
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_dense_eos && {python} benchmarks/bd_poly_pressure.py --s 0.1 --phi 0.56 --n 1000 --tau 40 --dt 5e-5 1e-4 2e-4 5e-4 --equilibrate-tau 50 --blocks 10 --seed 2302 --json {results}/bd_dense_eos/eos_s0.1_phi0.56_N1000.json.tmp
    && mv {results}/bd_dense_eos/eos_s0.1_phi0.56_N1000.json.tmp {results}/bd_dense_eos/eos_s0.1_phi0.56_N1000.json
  outputs:
  - '{results}/bd_dense_eos/eos_s0.1_phi0.56_N1000.json'
  estimate_cpu_s: 420
- id: eos_s0.1_phi0.52_N1000_repeat
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_dense_eos_repeat && {python} benchmarks/bd_poly_pressure.py --s 0.1 --phi 0.52 --n 1000 --tau 40 --dt 5e-5 1e-4 2e-4 5e-4 --equilibrate-tau 50 --blocks 10 --seed 2310 --json {results}/bd_dense_eos_repeat/eos_s0.1_phi0.52_N1000_s2310.json.tmp
    && mv {results}/bd_dense_eos_repeat/eos_s0.1_phi0.52_N1000_s2310.json.tmp {results}/bd_dense_eos_repeat/eos_s0.1_phi0.52_N1000_s2310.json
  outputs:
  - '{results}/bd_dense_eos_repeat/eos_s0.1_phi0.52_N1000_s2310.json'
  estimate_cpu_s: 560
- id: eos_s0.1_phi0.54_N1000_repeat
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_dense_eos_repeat && {python} benchmarks/bd_poly_pressure.py --s 0.1 --phi 0.54 --n 1000 --tau 40 --dt 5e-5 1e-4 2e-4 5e-4 --equilibrate-tau 50 --blocks 10 --seed 2311 --json {results}/bd_dense_eos_repeat/eos_s0.1_phi0.54_N1000_s2311.json.tmp
    && mv {results}/bd_dense_eos_repeat/eos_s0.1_phi0.54_N1000_s2311.json.tmp {results}/bd_dense_eos_repeat/eos_s0.1_phi0.54_N1000_s2311.json
  outputs:
  - '{results}/bd_dense_eos_repeat/eos_s0.1_phi0.54_N1000_s2311.json'
  estimate_cpu_s: 580
- id: eos_s0.1_phi0.56_N1000_repeat
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_dense_eos_repeat && {python} benchmarks/bd_poly_pressure.py --s 0.1 --phi 0.56 --n 1000 --tau 40 --dt 5e-5 1e-4 2e-4 5e-4 --equilibrate-tau 50 --blocks 10 --seed 2312 --json {results}/bd_dense_eos_repeat/eos_s0.1_phi0.56_N1000_s2312.json.tmp
    && mv {results}/bd_dense_eos_repeat/eos_s0.1_phi0.56_N1000_s2312.json.tmp {results}/bd_dense_eos_repeat/eos_s0.1_phi0.56_N1000_s2312.json
  outputs:
  - '{results}/bd_dense_eos_repeat/eos_s0.1_phi0.56_N1000_s2312.json'
  estimate_cpu_s: 680
