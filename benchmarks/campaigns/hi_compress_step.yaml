name: hi_compress_step
description: 'Issue 21 item 3: the project''s ASDB-nf compression runs (hi_closures, from phi 0.01) give Pi_B - 1 and kappa_B within 1.2 sigma of Tables 6.4/6.6 but kappa_H 15-30 % below Table 6.7 (-1.4
  ... -2.5 sigma) at N = 27 and N = 100 alike. In equilibrium the project showed (docs/sd.md) that Table 5.11''s kappa_H carries the contact excess of its sampling step (+9 ... +22 % over dt -> 0, linear
  in sqrt(dt)); the compression runs use the project''s default ASDB-nf step 1e-3/max(1,|Pe|) a^2/2D, half the thesis''s 1e-3 b^2/D = 2e-3 a^2/2D. This plan repeats the N = 27 runs of both rows (Pe -1.2917
  and -12.917) at the thesis step dt 2e-3, 8 realisations per row (two jobs of 4; the default-step N = 27 sets have 16). Cost: the default-step jobs took 277-329 CPU s for 4 realisations; half the steps,
  170 s per job with margin. Outputs in hi_compress_dt0.002/ under the hi_closures file names, so benchmarks/hi_closures_analysis.py --results on that folder compares them with Tables 6.4/6.6/6.7 as it
  does the default-step runs.'
jobs:
- id: asd_compress_row10_N27_s40_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - compress
  - --pe
  - '-1.2917'
  - --n
  - '27'
  - --runs
  - '4'
  - --phi-targets
  - '0.15'
  - '0.2'
  - '0.25'
  - '0.3'
  - --seed
  - '40'
  - --phi-start
  - '0.01'
  - --dt
  - 2e-3
  - --out
  - '{results}/hi_compress_dt0.002/asd_compress_row10_N27_s40.json'
  outputs:
  - '{results}/hi_compress_dt0.002/asd_compress_row10_N27_s40.json'
  estimate_cpu_s: 170
- id: asd_compress_row10_N27_s41_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - compress
  - --pe
  - '-1.2917'
  - --n
  - '27'
  - --runs
  - '4'
  - --phi-targets
  - '0.15'
  - '0.2'
  - '0.25'
  - '0.3'
  - --seed
  - '41'
  - --phi-start
  - '0.01'
  - --dt
  - 2e-3
  - --out
  - '{results}/hi_compress_dt0.002/asd_compress_row10_N27_s41.json'
  outputs:
  - '{results}/hi_compress_dt0.002/asd_compress_row10_N27_s41.json'
  estimate_cpu_s: 170
- id: asd_compress_row100_N27_s40_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - compress
  - --pe
  - '-12.917'
  - --n
  - '27'
  - --runs
  - '4'
  - --phi-targets
  - '0.15'
  - '0.2'
  - '0.25'
  - '0.3'
  - --seed
  - '40'
  - --phi-start
  - '0.01'
  - --dt
  - 2e-3
  - --out
  - '{results}/hi_compress_dt0.002/asd_compress_row100_N27_s40.json'
  outputs:
  - '{results}/hi_compress_dt0.002/asd_compress_row100_N27_s40.json'
  estimate_cpu_s: 170
- id: asd_compress_row100_N27_s41_dt0.002
  command:
  - '{python}'
  - -m
  - micro
  - asd
  - compress
  - --pe
  - '-12.917'
  - --n
  - '27'
  - --runs
  - '4'
  - --phi-targets
  - '0.15'
  - '0.2'
  - '0.25'
  - '0.3'
  - --seed
  - '41'
  - --phi-start
  - '0.01'
  - --dt
  - 2e-3
  - --out
  - '{results}/hi_compress_dt0.002/asd_compress_row100_N27_s41.json'
  outputs:
  - '{results}/hi_compress_dt0.002/asd_compress_row100_N27_s41.json'
  estimate_cpu_s: 170
