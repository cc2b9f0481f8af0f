# Paper scale (seed 002 for S1): for a cluster, through the SLURM profile:
#   snakemake --profile config/profiles/slurm --configfile config/paper.yaml
# About 1e11 particle-steps per velocity (REFERENCE "Cost of the papers' runs").
seed: 20261212            # master seed
threads: 2                # threads per simulation job (results do not depend on it)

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
  velocities: [0.5, 1.0, 1.5, 2.0, 2.5]   # V_s (m/s)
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
