# Default study: every scene at the scale that fits 30 minutes on 2 cores.
# Keys, types, ranges and defaults: config/schema.yaml (validated at load).
seed: 20261212            # master seed of every random draw (packings)
threads: 2                # NUMBA_NUM_THREADS of each simulation rule; results do not depend on it

plane_shear:              # scene S1: 2D plane shear of frictional disks (seed 002)
  enabled: true           # build its figures and tables in `rule all`
  grains:
    diameter: 1.0e-3      # mean diameter d (m)
    polydispersity: 0.2   # diameters uniform in d(1 +- 0.2)
    density: 2210.0       # rho (kg/m^3), mass per unit thickness rho*pi*r^2
  contact:
    kappa: 1.0e+4         # k_n/P, as in the paper
    kt_ratio: 0.5         # k_t/k_n
    mu: 0.4               # Coulomb friction mu_c, grains and plates
    restitution: 0.1      # e
  integration:
    n_c: 50               # dt = t_c/50
    skin: 0.2             # Verlet skin (d)
    max_overlap: 0.1      # stability guard (fraction of d)
  coarse_grain:
    kernel: gaussian      # truncated Gaussian, cut at 3w
    width: 1.0            # w (d)
    spacing: 0.5          # profile grid spacing (d)
    steady_from: 0.5      # steady window: second half of each run
    blocks: 5             # block averages for standard errors
  width: 40               # L/d (paper: 200)
  height: 24              # H/d (paper: 96); V_s scaled by H/96 keeps I
  solid_fraction: 0.84    # sets N = phi L H / <pi r^2>
  pressure: 50.0          # P (Pa)
  packing_time: 0.5       # longest time of each packing phase (s)
  velocities: [0.5, 1.0, 1.5, 2.0, 2.5]   # paper's V_s (m/s) -> I = 0.033 ... 0.17
  duration: 2.0           # simulated shear time per run (s)
  series_every: 200       # steps between series samples
  snapshot_every: 4000    # steps between snapshots with contacts
