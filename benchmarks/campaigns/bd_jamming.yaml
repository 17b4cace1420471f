name: bd_jamming
description: 'Issue 20 stage 1 production: BD (no HI) compression to jamming of hard spheres, polydisperse S = 0.1 (uniform diameters: 5-10 % is typical of colloidal silica and suppresses crystallisation,
  which the S = 0 runs flag) and monodisperse S = 0, at Pe = -1e-2 and -1e-3 first (they decide the macro scenes'' filter cake at phi 0.52-0.64), then -0.1, -1, and -1e-4 last. Each realisation starts from
  a state equilibrated at phi = 0.40 and is compressed until Pi/nkT > 100 (or phi = 0.66) with the adaptive step dt = min(2e-4, (6c/Z)^2), c = 0.05 (pressure bias -1.6c = -8 % above Z = 21, docs/bd.md);
  N = 1000 (measured error of Pi per sqrt(CPU-s) 1.3-1.8x smaller than N = 500 at the same cost, Pe = -0.1). Output per job: the trajectory Pi(phi) in bins of 0.005 (mean and error over its realisations,
  and each realisation''s bins for merging jobs), phi_jam (free-volume fit on Z >= 30, per realisation), kappa_P at the targets, crystallised, the bond order every 0.02 in phi. Jobs are seed blocks (merge
  them by trajectory_runs); each checkpoints per realisation in {results}/bd_jamming/ckpt and resumes from it. Estimates: CPU seconds per realisation measured on this machine at load 5-6 (Pe -1e-3: 603
  s, -1e-2: 68 s, -0.1: 13 s, N = 1000, S = 0.1; S = 0 at -1e-2: 42 s; -1e-4 at N = 500 scaled from -1e-3) with a 15 % margin; total 5.4 core-hours. kappa_P at |Pe| <= 1e-2 is below the statistical resolution
  of these runs (Pi - Pi0 ~ 4 kappa |Pe|/(3 phi) << the error of Pi); they give Pi0(phi) up to the glass and phi_J(Pe). Reordered after the first job (the machine runs production at ~30 % of a core while
  helpers work): one block of every (S, Pe) first, then the extra realisations. Finite-size check (fifth sitting): the two N = 500 realisations at Pe -1e-4 sit 0.4-1.7 % above the BMCSL EOS below the glass
  (up to 3.3 sigma) where the N = 1000 Pe -1e-3 ones are within 0.5 %; two jobs of 2 realisations at N = 500, Pe -1e-3 (est. 300 CPU s each) tell an N = 500 size effect from a rate effect. Result of the
  check: at Pe -1e-3 the N = 500 realisations (4) sit +2.39 +- 0.63 % above BMCSL below the glass against +2.23 +- 0.26 % for N = 1000: no size effect within 0.7 %. The Pe -1e-4 pair''s +1.28 % is then
  not N = 500; two more Pe -1e-4 realisations (b2, b3; 2518 CPU s measured for b1) make the 4 that MIN_PI0_RUNS asks for and tell whether the dense-fluid excess is rate-dependent (kappa at -1e-4 would be
  ~5x the -1e-3 one) or scatter. Extension (seventh sitting): a fifth Pe = -1e-4 realisation (b4, seed 21044; block 3 took 2741 CPU s, estimate 3000): the glass Pi0 and phi_J rest on four.'
jobs:
- id: jam_s0.1_pe-0.01_N1000_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.01 --n 1000 --runs 4 --seed 21020 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.01_N1000_b0.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.01_N1000_b0.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.01_N1000_b0.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.01_N1000_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.01_N1000_b0.json'
  estimate_cpu_s: 312
- id: jam_s0.1_pe-0.001_N1000_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 1000 --runs 2 --seed 21030 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.001_N1000_b0.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b0.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b0.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b0.json'
  estimate_cpu_s: 1386
- id: jam_s0.1_pe-0.1_N1000_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.1 --n 1000 --runs 8 --seed 21010 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.1_N1000_b0.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.1_N1000_b0.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.1_N1000_b0.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.1_N1000_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.1_N1000_b0.json'
  estimate_cpu_s: 119
- id: jam_s0.1_pe-1_N1000_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -1 --n 1000 --runs 8 --seed 21000 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-1_N1000_b0.h5 --json > {results}/bd_jamming/jam_s0.1_pe-1_N1000_b0.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-1_N1000_b0.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-1_N1000_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-1_N1000_b0.json'
  estimate_cpu_s: 92
- id: jam_s0_pe-0.01_N1000_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.01 --n 1000 --runs 4 --seed 22020 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.0 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0_pe-0.01_N1000_b0.h5 --json > {results}/bd_jamming/jam_s0_pe-0.01_N1000_b0.json.tmp && mv {results}/bd_jamming/jam_s0_pe-0.01_N1000_b0.json.tmp
    {results}/bd_jamming/jam_s0_pe-0.01_N1000_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0_pe-0.01_N1000_b0.json'
  estimate_cpu_s: 206
- id: jam_s0_pe-0.1_N1000_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.1 --n 1000 --runs 8 --seed 22010 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.0 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0_pe-0.1_N1000_b0.h5 --json > {results}/bd_jamming/jam_s0_pe-0.1_N1000_b0.json.tmp && mv {results}/bd_jamming/jam_s0_pe-0.1_N1000_b0.json.tmp
    {results}/bd_jamming/jam_s0_pe-0.1_N1000_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0_pe-0.1_N1000_b0.json'
  estimate_cpu_s: 119
- id: jam_s0_pe-1_N1000_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -1 --n 1000 --runs 8 --seed 22000 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.0 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0_pe-1_N1000_b0.h5 --json > {results}/bd_jamming/jam_s0_pe-1_N1000_b0.json.tmp && mv {results}/bd_jamming/jam_s0_pe-1_N1000_b0.json.tmp
    {results}/bd_jamming/jam_s0_pe-1_N1000_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0_pe-1_N1000_b0.json'
  estimate_cpu_s: 92
- id: jam_s0.1_pe-0.001_N1000_b1
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 1000 --runs 2 --seed 21031 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.001_N1000_b1.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b1.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b1.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b1.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b1.json'
  estimate_cpu_s: 1386
- id: jam_s0.1_pe-0.01_N1000_b1
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.01 --n 1000 --runs 4 --seed 21021 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.01_N1000_b1.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.01_N1000_b1.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.01_N1000_b1.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.01_N1000_b1.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.01_N1000_b1.json'
  estimate_cpu_s: 312
- id: jam_s0_pe-0.001_N1000_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 1000 --runs 2 --seed 22030 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.0 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0_pe-0.001_N1000_b0.h5 --json > {results}/bd_jamming/jam_s0_pe-0.001_N1000_b0.json.tmp && mv {results}/bd_jamming/jam_s0_pe-0.001_N1000_b0.json.tmp
    {results}/bd_jamming/jam_s0_pe-0.001_N1000_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0_pe-0.001_N1000_b0.json'
  estimate_cpu_s: 1386
- id: jam_s0_pe-0.01_N1000_b1
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.01 --n 1000 --runs 4 --seed 22021 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.0 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0_pe-0.01_N1000_b1.h5 --json > {results}/bd_jamming/jam_s0_pe-0.01_N1000_b1.json.tmp && mv {results}/bd_jamming/jam_s0_pe-0.01_N1000_b1.json.tmp
    {results}/bd_jamming/jam_s0_pe-0.01_N1000_b1.json
  outputs:
  - '{results}/bd_jamming/jam_s0_pe-0.01_N1000_b1.json'
  estimate_cpu_s: 206
- id: jam_s0.1_pe-0.001_N1000_b2
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 1000 --runs 2 --seed 21032 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.001_N1000_b2.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b2.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b2.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b2.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b2.json'
  estimate_cpu_s: 1386
- id: jam_s0.1_pe-0.001_N1000_b3
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 1000 --runs 2 --seed 21033 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.001_N1000_b3.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b3.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b3.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b3.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b3.json'
  estimate_cpu_s: 1386
- id: jam_s0_pe-0.001_N1000_b1
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 1000 --runs 2 --seed 22031 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.0 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0_pe-0.001_N1000_b1.h5 --json > {results}/bd_jamming/jam_s0_pe-0.001_N1000_b1.json.tmp && mv {results}/bd_jamming/jam_s0_pe-0.001_N1000_b1.json.tmp
    {results}/bd_jamming/jam_s0_pe-0.001_N1000_b1.json
  outputs:
  - '{results}/bd_jamming/jam_s0_pe-0.001_N1000_b1.json'
  estimate_cpu_s: 1386
- id: jam_s0.1_pe-0.001_N1000_b4
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 1000 --runs 2 --seed 21034 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.001_N1000_b4.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b4.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b4.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b4.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b4.json'
  estimate_cpu_s: 1386
- id: jam_s0.1_pe-0.001_N1000_b5
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 1000 --runs 2 --seed 21035 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.001_N1000_b5.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b5.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b5.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b5.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.001_N1000_b5.json'
  estimate_cpu_s: 1386
- id: jam_s0.1_pe-0.0001_N500_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.0001 --n 500 --runs 1 --seed 21040 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.0001_N500_b0.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b0.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b0.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b0.json'
  estimate_cpu_s: 3449
- id: jam_s0.1_pe-0.0001_N500_b1
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.0001 --n 500 --runs 1 --seed 21041 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.0001_N500_b1.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b1.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b1.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b1.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b1.json'
  estimate_cpu_s: 3449
- id: jam_s0.1_pe-0.001_N500_b0
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 500 --runs 2 --seed 21050 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.001_N500_b0.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.001_N500_b0.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.001_N500_b0.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.001_N500_b0.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.001_N500_b0.json'
  estimate_cpu_s: 693
- id: jam_s0.1_pe-0.001_N500_b1
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.001 --n 500 --runs 2 --seed 21051 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets 0.45
    0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.001_N500_b1.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.001_N500_b1.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.001_N500_b1.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.001_N500_b1.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.001_N500_b1.json'
  estimate_cpu_s: 693
- id: jam_s0.1_pe-0.0001_N500_b2
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.0001 --n 500 --runs 1 --seed 21042 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.0001_N500_b2.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b2.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b2.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b2.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b2.json'
  estimate_cpu_s: 2895
- id: jam_s0.1_pe-0.0001_N500_b3
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.0001 --n 500 --runs 1 --seed 21043 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.0001_N500_b3.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b3.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b3.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b3.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b3.json'
  estimate_cpu_s: 2895
- id: jam_s0.1_pe-0.0001_N500_b4
  command:
  - bash
  - -c
  - mkdir -p {results}/bd_jamming/ckpt && {python} -m micro bd compress --pe -0.0001 --n 500 --runs 1 --seed 21044 --phi-start 0.40 --phi-end 0.66 --pressure-stop 100 --polydispersity 0.1 --phi-targets
    0.45 0.5 0.52 0.55 0.58 0.6 0.62 --checkpoint {results}/bd_jamming/ckpt/jam_s0.1_pe-0.0001_N500_b4.h5 --json > {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b4.json.tmp && mv {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b4.json.tmp
    {results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b4.json
  outputs:
  - '{results}/bd_jamming/jam_s0.1_pe-0.0001_N500_b4.json'
  estimate_cpu_s: 3000
