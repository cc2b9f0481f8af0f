# Paper scale (seed 002 for S1): for a cluster, through the SLURM profile:
#   snakemake --profile config/profiles/slurm --configfile config/paper.yaml
# About 1e11 particle-steps per velocity (REFERENCE "Cost of the papers' runs").
seed: 20261212            # master seed
threads: 2                # threads per simulation job (results do not depend on it)
work_chunks: 8            # work split of each run: up to 8 threads per run (S3's jobs ask 8)

plane_shear:              # scene S1 as published
  enabled: true           # build its figures
  grains:
    diameter: 1.0e-3      # d = 1 mm
    polydispersity: 0.2   # +-20 %
    density: 2210.0       # rho (kg/m^3)
  contact:
    kappa: 1.0e+4         # k_n = 5e5 N/m at P = 50 Pa
    kt_ratio: 0.5         # k_t = 2.5e5 N/m
    mu: 0.4               # mu_c
    restitution: 0.1      # e
  integration:
    n_c: 50               # dt = t_c/50
    skin: 0.2             # Verlet skin (d)
    max_overlap: 0.1      # stability guard
  coarse_grain:
    kernel: gaussian      # truncated Gaussian
    width: 1.0            # w (d)
    spacing: 0.5          # grid spacing (d)
    steady_from: 0.675    # steady (stabilisation) stage after 27 s of 40 s
    blocks: 10            # block averages
  width: 200              # L = 200 d
  height: 96              # H = 96 d (N_p ~ 20 000)
  solid_fraction: 0.84    # initial phi
  pressure: 50.0          # P = 50 Pa
  packing_time: 2.0       # longest packing time (s)
  velocities: [0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5]   # V_s (m/s): the paper's and between them, 8 points for the table-2 fits
  transient_velocity: 0.5 # V_s of the transient figures 2, 4-8
  duration: 40.0          # 40 s per run
  series_every: 200       # steps between series samples
  snapshot_every: 1000    # the paper's snapshot cadence (large files: ~1 MB per snapshot)
  cost:                   # speed-vs-accuracy runs against the paper-scale run
    velocity: 0.5         # paper V_s of the variants
    variants:             # name: overrides (height, width in d; duration s; kappa; n_c)
      H24: {height: 24, width: 50, duration: 2.5}                   # the default study's order of size
      H48: {height: 48, width: 100, duration: 10.0}                 # half the paper's cell, t ~ H^2
      H96_k1e3: {kappa: 1.0e+3}                                     # 10x softer, paper cell
      H96_n25: {n_c: 25}                                            # dt = t_c/25, paper cell

inertial_shear:           # scene S2 as published (seed 004, disks): ~1e12 particle-steps in a soft DEM
  enabled: true           # build its figures and tables
  threads: 2              # threads per run (paper-scale cells are large)
  grains:
    diameter: 1.0e-3      # mean diameter d (m); D in [D_min, 2 D_min] = [0.72 d, 1.44 d]
    size_ratio: 2.0       # D_max/D_min
    density: 2210.0       # rho (kg/m^3)
  contact:
    kappa: 1.0e+4         # rigid limit (the paper: rigid contact dynamics)
    restitution: 0.05     # the paper's e = 0
  integration:
    n_c: 25               # dt = t_c/25
    skin: 0.2             # Verlet skin (d)
    max_overlap: 0.1      # stability guard
  coarse_grain:
    kernel: gaussian      # truncated Gaussian
    width: 0.5            # w (d)
    spacing: 0.5          # grid spacing (d)
    steady_from: 0.4      # steady window: the last 60 % of each run
    blocks: 10            # block averages
  width: 200              # L = 200 d
  height: 70              # H/d: 15 000 grains in 200 d x (H + 3 d) at nu = 0.84
  wall_thickness: 3       # glued layers 3 d thick
  pressure: 50.0          # sigma_yy (Pa)
  compression:            # isotropic frictionless compression (packing and RCP)
    start: 0.4            # random start
    strain: 4.0e-3        # largest linear strain per stage
    fine: 0.5             # smallest strain per stage x kappa
    relax: 10             # relaxation cycle (t_c)
    cycles: 20            # most cycles per stage
    stop: 2.0             # up to p = 2 sigma_yy
    max_stages: 20000     # give up after this many stages
  rcp:
    samples: 4            # independent samples
    grains: 15000         # the paper's number of grains
  inertial_numbers: [0.2, 0.1, 0.05, 0.02, 0.01, 3.0e-3, 1.0e-3, 3.0e-4, 1.0e-4, 3.0e-5, 1.0e-5, 6.2e-6]
  strain: 4.0             # strain 4 at small I ...
  min_time: 200           # ... to 50 at I = 0.25 (200 tau)
  samples: 2000           # series samples per run
  snapshots: 100          # snapshots with contacts per run
  probe:                  # stability at one small I
    inertial_number: 1.0e-3
    strain: 2.0
    kappas: [1.0e+2, 1.0e+3, 1.0e+4, 1.0e+5]
    n_cs: [2, 3, 5, 10, 50]
    restitutions: [0.01, 0.2]

split_bottom:             # seed 001 as published: the quarter ring, 34 518 grains, 50 s at 0.01/s (cluster)
  enabled: true
  threads: 8
  cell: {inner_radius: 0.0147, slit_radius: 0.085, outer_radius: 0.110, filling_height: 0.04, wedge_angle: 1.5707963267948966}
  grains: {diameter: 2.2e-3, size_ratio: 2.0, density: 2000.0}
  contact: {kn: 100.0, restitution: 0.5, mu: 0.0, kt_ratio: 0.2857142857142857}
  gravity: 10.0
  frequency: 0.01         # ~3e6 steps of ~35 000 grains: 1e11 particle-steps, ~4 h on one core
  shear: {turns: 0.5, series_per_turn: 2000, snapshots_per_turn: 120, max_overlap: 0.3}
  probes: {}
  coarse_grain: {kernel: gaussian, width: 0.5, dr: 0.0025, dz: 0.0028, window_turns: 0.254, blocks: 5}

rheometer:                # seed 000's element test over the paper's grid (cluster: one SLURM job per run)
  enabled: true
  threads: 2
  materials:
    inertial_shear:
      pressures: [1.0e-1, 3.0e-2, 1.0e-2, 3.0e-3, 1.0e-3, 3.0e-4, 1.0e-4]
      inertial_numbers: [0.3, 0.2, 0.1, 0.05, 0.03, 0.01, 3.0e-3, 1.0e-3, 3.0e-4, 1.0e-4]
    plane_shear:
      pressures: [1.0e-1, 1.0e-2, 1.0e-3, 1.0e-4]
      inertial_numbers: [0.3, 0.2, 0.1, 0.05, 0.03, 0.01, 3.0e-3, 1.0e-3, 3.0e-4, 1.0e-4]
    split_bottom_mu0.01:  # seed 000's spheres (S3's grains, mu_p = 0.01): its grid, p* = p d/k_n
      scene: split_bottom
      contact: {mu: 0.01}
      pressures: [1.0e-1, 3.0e-2, 1.0e-2, 3.0e-3, 1.0e-3, 3.0e-4, 1.0e-4]
      inertial_numbers: [0.3, 0.2, 0.1, 0.05, 0.03, 0.01, 3.0e-3, 1.0e-3, 3.0e-4, 1.0e-4]
      grains: 4000        # L ~ 15 d
      start_fraction: 0.3
    split_bottom:         # S3's frictionless spheres (seed 001) over the band's p* range
      pressures: [1.0e-2, 3.0e-3, 1.0e-3]
      inertial_numbers: [0.3, 0.2, 0.1, 0.05, 0.03, 0.01, 3.0e-3, 1.0e-3, 3.0e-4, 1.0e-4]
      grains: 4000
      start_fraction: 0.3
  grains: 2000            # L ~ 45 d
  start_fraction: 0.5
  max_overlap: 0.5        # p* = 0.1 overlaps ~ 0.2 d
  servo: {gain: 0.5, every: 20, limit: 0.2}
  precision: {target: 0.01, slow_target: 0.01, slow_below: 0.01, min_window: 5.0, max_strain: 50.0,
              max_particle_steps: 2.0e+12}
  samples_per_strain: 50
  snapshots_per_strain: 2
  blocks: 10
  coarse_grain: {kernel: gaussian, width: 1.0, spacing: 0.5, steady_from: 0.5, blocks: 5}
  probes:
    material: inertial_shear
    pstar: 1.0e-3
    inertial: 0.01
    variants:
      N500: {grains: 500}
      N8000: {grains: 8000}
      gain0.2: {gain: 0.2}
      every80: {every: 80}

polygon_shear:            # scene S2b as published (seed 004, pentagons): 15 000 grains, I from 0.25 down to 1e-5
  enabled: true
  threads: 2
  grains:
    shape: pentagon
    diameter: 1.0e-3      # mean circumscribed diameter d (m); D in [D_min, 2 D_min]
    size_ratio: 2.0
    density: 2210.0
  contact:
    kappa: 1.0e+4         # rigid limit (the paper: rigid contact dynamics)
    restitution: 0.05     # the paper's e = 0
  integration:
    n_c: 25
    skin: 0.2
    max_overlap: 0.1
  coarse_grain:
    kernel: gaussian
    width: 0.5
    spacing: 0.5
    steady_from: 0.4
    blocks: 10
  width: 200              # L = 200 d
  height: 52              # H/d: 14 940 pentagons (each 0.76 of its circumscribed disk) in 200 d x (H + 3 d) at nu = 0.84
  wall_thickness: 3
  pressure: 50.0
  compression:
    start: 0.4
    strain: 4.0e-3
    fine: 0.5
    relax: 10
    cycles: 20
    stop: 2.0
    max_stages: 20000
  rcp:
    samples: 4
    grains: 15000
    relax_cycles: [10, 100]
  inertial_numbers: [0.25, 0.2, 0.1, 0.05, 0.02, 0.01, 3.0e-3, 1.0e-3, 3.0e-4, 1.0e-4, 4.7e-5, 1.0e-5]
  strain: 4.0             # strain 4 at small I ...
  min_time: 200           # ... to 50 at I = 0.25
  samples: 2000
  snapshots: 100
  probe:                  # the rigid limit, dt and e for pentagons at one small I
    inertial_number: 1.0e-3
    strain: 2.0
    kappas: [1.0e+3, 1.0e+4, 1.0e+5]
    n_cs: [10, 50]
    restitutions: [0.01, 0.2]
