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
  transient_velocity: 1.0 # V_s of the transient figures (one of velocities)
  duration: 0.1           # shear time per run (s)
  series_every: 100       # steps between series samples
  snapshot_every: 1000    # steps between snapshots
  cost:                   # one tiny speed-vs-accuracy variant (plumbing only)
    velocity: 1.0         # paper V_s of the variant (one of velocities)
    variants:
      H8: {height: 8, width: 10, duration: 0.05}   # smaller than the smoke cell

inertial_shear:           # scene S2 at a toy size
  enabled: true           # build its figures and tables in `rule all`
  threads: 1              # one thread per run, two runs at once (small cells)
  grains:
    diameter: 1.0e-3      # mean diameter d (m); D in [D_min, 2 D_min], equal area per diameter class
    size_ratio: 2.0       # D_max/D_min
    density: 2210.0       # rho (kg/m^3)
  contact:
    kappa: 1.0e+3         # k_n/sigma_yy: softer, fewer steps
    restitution: 0.05     # e -> 0 (dashpot at 0.69 of critical; see the e probes)
  integration:
    n_c: 25               # dt = t_c/25 (see the n_c probes)
    skin: 0.2             # Verlet skin (d)
    max_overlap: 0.1      # stability guard (fraction of d)
  coarse_grain:
    kernel: gaussian      # truncated Gaussian, cut at 3w
    width: 0.5            # w (d)
    spacing: 0.5          # profile grid spacing (d)
    steady_from: 0.4      # steady window: the last 60 % of each run
    blocks: 2             # two blocks
  width: 8                # L/d
  height: 10              # H/d
  wall_thickness: 3       # glued layers 3 d thick, as in the paper
  pressure: 50.0          # sigma_yy (Pa)
  compression:            # RCP: isotropic frictionless compression of periodic samples
    start: 0.4            # random start at nu = 0.4
    strain: 1.0e-2        # largest linear strain per stage
    fine: 0.5             # smallest strain per stage x kappa
    relax: 5              # relaxation cycle (t_c)
    cycles: 20            # most cycles per stage
    stop: 2.0             # up to p = 2 sigma_yy
    max_stages: 3000      # give up (error) after this many stages
  rcp:
    samples: 2            # independent samples
    grains: 40            # grains per sample
  inertial_numbers: [0.2, 0.05]   # nominal I
  strain: 0.5             # shear strain per run
  min_time: 5             # at least 5 tau
  samples: 40             # series samples per run
  snapshots: 6            # snapshots per run
  continued:              # below the sweep: runs from the sheared end state of the run above
    inertial_numbers: [0.02]
    strain: 0.25
    kappas: [3.0e+3]      # its rigid-limit repeat
  probe:                  # stability: one parameter varied at a time from the values above
    inertial_number: 0.1  # nominal I of the probes
    strain: 0.3           # strain per probe
    kappas: [1.0e+2, 1.0e+3]
    n_cs: [2]             # refused by the engine
    restitutions: [0.2]

split_bottom:             # scene S3 at a toy size: a shallow ring of ~550 grains, a fraction of a turn
  enabled: true
  cell: {inner_radius: 0.06, filling_height: 0.012}
  frequency: 0.25
  shear: {turns: 0.04, series_per_turn: 2000, snapshots_per_turn: 500}
  probes:
    f0.5: {frequency: 0.5}
  coarse_grain: {window_turns: 0.024, blocks: 3}
  analysis: {min_pressure: 20.0, kernel_widths: [1.0, 2.0], kernel_every: 2, anisotropy: {min_points: 4}}

rheometer:                # homogeneous shear at fixed p of the other scenes' grains (seed 000's element test)
  enabled: true
  materials:
    inertial_shear:       # S2's frictionless disks: a level's head continuing the softer level's
      pressures: [1.0e-2, 1.0e-3]
      inertial_numbers: [0.3]
    plane_shear:          # S1's frictional disks (a soft level: its loose start compresses in a few strain units)
      pressures: [1.0e-2]
      inertial_numbers: [0.3]
    split_bottom:         # S3's spheres (3D, p* = p d/k_n)
      pressures: [1.0e-2]
      inertial_numbers: [0.3]
      start_fraction: 0.3 # 3D RSA reaches ~0.38
  grains: 64
  precision: {target: 0.03, slow_target: 0.03, min_window: 2.0, max_strain: 12.0}
  samples_per_strain: 20
  snapshots_per_strain: 2
  blocks: 4
  probes:                 # the box-size check at the first run (both from a loose start)
    material: inertial_shear
    pstar: 1.0e-2
    inertial: 0.3
    variants:
      N128: {grains: 128}

polygon_shear:            # scene S2b (pentagons) at a toy size
  enabled: true
  threads: 1
  grains:
    shape: pentagon
    diameter: 1.0e-3
    size_ratio: 2.0
    density: 2210.0
  contact:
    kappa: 1.0e+3         # softer, fewer steps
    restitution: 0.05
  integration:
    n_c: 25
    skin: 0.2
    max_overlap: 0.1
  coarse_grain:
    kernel: gaussian
    width: 0.5
    spacing: 0.5
    steady_from: 0.4
    blocks: 2
  width: 8
  height: 10
  wall_thickness: 3
  pressure: 50.0
  compression:
    start: 0.4
    strain: 1.0e-2
    fine: 0.5
    relax: 5
    cycles: 20
    stop: 2.0
    max_stages: 3000
  rcp:
    samples: 2
    grains: 40
    relax_cycles: [5]
  inertial_numbers: [0.2, 0.05]
  strain: 0.5
  min_time: 5
  samples: 40
  snapshots: 6
  continued:
    inertial_numbers: [0.02]
    strain: 0.25
    kappas: []
  probe:
    inertial_number: 0.1
    strain: 0.3
    kappas: [3.0e+3]
    n_cs: []
    restitutions: []
