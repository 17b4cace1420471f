name: bd_shear_dense
description: 'Green-Kubo shear viscosity eta_B of the cake mixture (S = 0.1, uniform diameters, no HI) in the dense fluid, where the default bundle has only the equal-sphere Table 5.12 (to phi 0.55) and
  extrapolates above (25-91 % errors at 0.58-0.62; README). Pilot (seventh sitting, not committed): phi 0.55, N = 1000, 20 tau equilibrated + 100 tau at dt 2e-4: eta_B = 38.1 +- 5.3 (14 %; Table 5.12 for
  equal spheres 59.7) in 246 CPU s on loaded cores, the data part 93 % of the integral (window to lag 2.5). So 400 tau per run (2e6 steps, about 1000 CPU s, +10 %) and two seeds per phi give about +-5 %;
  phi 0.50, 0.52, 0.55, 0.56 (the metastable fluid measured by bd_dense_eos), and one equal-sphere run at 0.52 against Table 5.12 (18.51 +- 0.02) as the check of the protocol. Order: one seed at every phi,
  the check, then the second seeds. Not yet run; the glass (0.58-0.62) needs a shear-stress measurement under compression, which no engine has yet. Eighth sitting: the first seeds at 0.55-0.56 had their
  fit window at the largest lag kept (5 tau), so the second seeds keep lags to 20 tau (--max-lag-tau 20; block length 40 tau) and report gk_lag_convergence, eta_B cut at 1.25 ... 20 tau from the same data,
  the check of where the integral converges. The equal-sphere check at 0.52 (s4700) gave 14.9 +- 1.1 against Table 5.12 18.51 (-3.2 sigma), so a second equal-sphere seed (s4701) keeps lags to 20 tau too:
  with the data-only integrals of gk_lag_convergence it tells a tail-model shortfall (the tail is fitted with the dilute time scale s = 1) from a difference of the runs. s4701 gave 13.30 +- 0.45 with a
  data-only integral that stops growing after 2.5 tau (11.3 +- 1.5 to 10 tau), so Table 5.12 at 0.52 carries area the data do not show; equal-sphere runs at 0.45 and 0.50 (s4702, s4703) map where the project
  and the table part. s4621 (phi 0.55, lags to 20 tau) showed the first seeds at 0.55-0.56 unconverged: eta_B cut at 5 tau 47.6 +- 4.9, at 10-20 tau 56.8 +- 7.0, the data-only integral still rising to 64.6
  +- 10.9 at 20 tau. A run counts only where its fit window ends before its longest lag; third seeds at 0.55 and 0.56 (s4622, s4632) with lags to 20 tau. Eighth sitting, last: two 800 tau equal-sphere runs
  at 0.52 (s4704, s4705; blocks of 80 tau) to test the 2.1 sigma shortfall against Table 5.12 there with longer blocks. Ninth sitting: the S = 0.1 cake nodes rerun at 800 tau (4e6 steps, blocks of 80 tau,
  lags to 20 tau), two seeds at 0.52, 0.55, 0.56 and one at 0.50 (about 11100 CPU s, 3.1 core-h), because the 800 tau equal-sphere runs at 0.52 gave 1.16x the 400 tau ones; the nodes then pool only the
  longest runs at each (S, phi).'
jobs:
- id: eta_s0.1_phi0.5_N1000_s4600
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.5 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --seed 4600 --json --no-progress > {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4600.json.tmp
    && mv {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4600.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4600.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4600.json'
  estimate_cpu_s: 1100
- id: eta_s0.1_phi0.52_N1000_s4610
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.52 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --seed 4610 --json --no-progress > {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4610.json.tmp
    && mv {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4610.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4610.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4610.json'
  estimate_cpu_s: 1100
- id: eta_s0.1_phi0.55_N1000_s4620
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.55 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --seed 4620 --json --no-progress > {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4620.json.tmp
    && mv {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4620.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4620.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4620.json'
  estimate_cpu_s: 1100
- id: eta_s0.1_phi0.56_N1000_s4630
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.56 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --seed 4630 --json --no-progress > {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4630.json.tmp
    && mv {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4630.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4630.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4630.json'
  estimate_cpu_s: 1100
- id: eta_s0_phi0.52_N1000_s4700
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.52 --n 1000 --polydispersity 0 --steps 2000000 --equilibrate-tau 50 --blocks 10 --seed 4700 --json --no-progress > {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4700.json.tmp
    && mv {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4700.json.tmp {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4700.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4700.json'
  estimate_cpu_s: 1100
- id: eta_s0.1_phi0.5_N1000_s4601
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.5 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4601 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4601.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4601.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4601.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4601.json'
  estimate_cpu_s: 1100
- id: eta_s0.1_phi0.52_N1000_s4611
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.52 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4611 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4611.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4611.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4611.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4611.json'
  estimate_cpu_s: 1100
- id: eta_s0.1_phi0.55_N1000_s4621
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.55 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4621 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4621.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4621.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4621.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4621.json'
  estimate_cpu_s: 1100
- id: eta_s0.1_phi0.56_N1000_s4631
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.56 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4631 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4631.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4631.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4631.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4631.json'
  estimate_cpu_s: 1100
- id: eta_s0_phi0.52_N1000_s4701
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.52 --n 1000 --polydispersity 0 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4701 --json --no-progress
    > {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4701.json.tmp && mv {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4701.json.tmp {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4701.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4701.json'
  estimate_cpu_s: 450
- id: eta_s0_phi0.45_N1000_s4702
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.45 --n 1000 --polydispersity 0 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4702 --json --no-progress
    > {results}/bd_shear_dense/eta_s0_phi0.45_N1000_s4702.json.tmp && mv {results}/bd_shear_dense/eta_s0_phi0.45_N1000_s4702.json.tmp {results}/bd_shear_dense/eta_s0_phi0.45_N1000_s4702.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0_phi0.45_N1000_s4702.json'
  estimate_cpu_s: 450
- id: eta_s0_phi0.5_N1000_s4703
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.5 --n 1000 --polydispersity 0 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4703 --json --no-progress
    > {results}/bd_shear_dense/eta_s0_phi0.5_N1000_s4703.json.tmp && mv {results}/bd_shear_dense/eta_s0_phi0.5_N1000_s4703.json.tmp {results}/bd_shear_dense/eta_s0_phi0.5_N1000_s4703.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0_phi0.5_N1000_s4703.json'
  estimate_cpu_s: 450
- id: eta_s0.1_phi0.55_N1000_s4622
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.55 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4622 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4622.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4622.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4622.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4622.json'
  estimate_cpu_s: 1100
- id: eta_s0.1_phi0.56_N1000_s4632
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.56 --n 1000 --polydispersity 0.1 --steps 2000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4632 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4632.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4632.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4632.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4632.json'
  estimate_cpu_s: 1100
- id: eta_s0_phi0.52_N1000_s4704_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.52 --n 1000 --polydispersity 0 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4704 --json --no-progress
    > {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4704_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4704_tau800.json.tmp {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4704_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4704_tau800.json'
  estimate_cpu_s: 800
- id: eta_s0_phi0.52_N1000_s4705_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.52 --n 1000 --polydispersity 0 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4705 --json --no-progress
    > {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4705_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4705_tau800.json.tmp {results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4705_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0_phi0.52_N1000_s4705_tau800.json'
  estimate_cpu_s: 800
- id: eta_s0.1_phi0.56_N1000_s4633_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.56 --n 1000 --polydispersity 0.1 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4633 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4633_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4633_tau800.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4633_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4633_tau800.json'
  estimate_cpu_s: 1850
- id: eta_s0.1_phi0.55_N1000_s4623_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.55 --n 1000 --polydispersity 0.1 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4623 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4623_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4623_tau800.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4623_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4623_tau800.json'
  estimate_cpu_s: 1700
- id: eta_s0.1_phi0.52_N1000_s4612_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.52 --n 1000 --polydispersity 0.1 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4612 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4612_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4612_tau800.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4612_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4612_tau800.json'
  estimate_cpu_s: 1400
- id: eta_s0.1_phi0.5_N1000_s4602_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.5 --n 1000 --polydispersity 0.1 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4602 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4602_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4602_tau800.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4602_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.5_N1000_s4602_tau800.json'
  estimate_cpu_s: 1200
- id: eta_s0.1_phi0.56_N1000_s4634_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.56 --n 1000 --polydispersity 0.1 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4634 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4634_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4634_tau800.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4634_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.56_N1000_s4634_tau800.json'
  estimate_cpu_s: 1850
- id: eta_s0.1_phi0.55_N1000_s4624_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.55 --n 1000 --polydispersity 0.1 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4624 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4624_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4624_tau800.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4624_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.55_N1000_s4624_tau800.json'
  estimate_cpu_s: 1700
- id: eta_s0.1_phi0.52_N1000_s4613_tau800
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_shear_dense && {python} -m micro bd equilibrium --phi 0.52 --n 1000 --polydispersity 0.1 --steps 4000000 --equilibrate-tau 50 --blocks 10 --max-lag-tau 20 --seed 4613 --json --no-progress
    > {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4613_tau800.json.tmp && mv {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4613_tau800.json.tmp {results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4613_tau800.json
  outputs:
  - '{results}/bd_shear_dense/eta_s0.1_phi0.52_N1000_s4613_tau800.json'
  estimate_cpu_s: 1400
