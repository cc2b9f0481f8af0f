# Smoke study: the whole chain on real (tiny) simulations in well under 2 minutes.
# Used by the tests; numbers from it are not physics, only plumbing.
seed: 7                   # master seed of every random draw
threads: 1                # one thread per rule: the test suite runs rules in parallel

plane_shear:              # scene S1 at a toy size
  enabled: true           # build its figure in `rule all`
  grains:
    diameter: 1.0e-3      # mean diameter d (m)
    polydispersity: 0.2   # diameters uniform in d(1 +- 0.2)
    density: 2210.0       # rho (kg/m^3)
  contact:
    kappa: 1.0e+3         # k_n/P: softer than the paper, fewer steps
    kt_ratio: 0.5         # k_t/k_n
    mu: 0.4               # Coulomb friction
    restitution: 0.1      # e
  integration:
    n_c: 25               # dt = t_c/25 (coarse, still stable)
    skin: 0.2             # Verlet skin (d)
    max_overlap: 0.1      # stability guard (fraction of d)
  coarse_grain:
    kernel: gaussian      # truncated Gaussian
    width: 1.0            # w (d)
    spacing: 0.5          # grid spacing (d)
    steady_from: 0.5      # second half of each run
    blocks: 2             # two blocks: the smallest error estimate
  width: 12               # L/d
  height: 10              # H/d
  solid_fraction: 0.84    # N = phi L H / <pi r^2>
  pressure: 50.0          # P (Pa)
  packing_time: 0.3       # longest time of each packing phase (s)
  velocities: [1.0, 2.5]  # paper's V_s (m/s)
  duration: 0.1           # shear time per run (s)
  series_every: 100       # steps between series samples
  snapshot_every: 1000    # steps between snapshots
