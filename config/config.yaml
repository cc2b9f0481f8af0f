# Default study: every scene at the scale that fits 30 minutes on 2 cores.
# Keys, types, ranges and defaults: config/schema.yaml (validated at load).
seed: 20261212            # master seed of every random draw (packings)
threads: 2                # NUMBA_NUM_THREADS of each simulation rule; results do not depend on it
work_chunks: 2            # work split of each run's kernels: at most 2 threads per run (results depend on it)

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
  height: 20              # H/d (paper: 96); V_s scaled by H/96 keeps I (docs/s1.md)
  solid_fraction: 0.84    # sets N = phi L H / <pi r^2>
  pressure: 50.0          # P (Pa)
  servo_damping_ratio: 0.0 # top plate: a free body under the load P L (1: critically damped; docs/s1.md)
  packing_time: 0.5       # longest time of each packing phase (s)
  velocities: [0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5]   # paper's V_s (m/s) -> I = 0.03 ... 0.17; 8 points for the 3 parameters of each table-2 fit (beyond 2.5 the bulk I stalls near 0.19: plate slip, docs/s1.md)
  transient_velocity: 0.5 # V_s of the transient figures 2, 4-8 (as in the paper)
  duration: 2.5           # simulated shear time per run (s): ~2.5 x the stabilisation time t_S at H = 20 d
  min_strain: 40          # and at least strain 40 (V_s < 1.6 run longer: 7.7 s at 0.5), so every steady window holds 20 strain units
  series_every: 200       # steps between series samples
  snapshot_every: 5000    # steps between snapshots with contacts (~190 per run)
  cost:                   # speed-vs-accuracy runs (s1_cost_accuracy), each its own packing and run
    velocity: 0.5         # paper V_s of the variants; the default run at it is the reference
    variants:             # name: overrides (height, width in d; duration s; kappa; n_c)
      H12: {height: 12, width: 24, duration: 0.9}                  # smaller cell, t ~ H^2
      H16: {height: 16, width: 32, duration: 1.6}                  # intermediate cell
      H12_k1e3: {height: 12, width: 24, duration: 0.9, kappa: 1.0e+3}  # 10x softer
      H12_n25: {height: 12, width: 24, duration: 0.9, n_c: 25}     # dt = t_c/25
      H12_n100: {height: 12, width: 24, duration: 0.9, n_c: 100}   # dt = t_c/100

inertial_shear:           # scene S2: inertial shear of frictionless disks between glued-grain walls (seed 004)
  enabled: true           # build its figures and tables in `rule all`
  threads: 1              # one thread per run, two runs at once (small cells)
  grains:
    diameter: 1.0e-3      # mean diameter d (m); D in [D_min, 2 D_min], equal area per diameter class
    size_ratio: 2.0       # D_max/D_min
    density: 2210.0       # rho (kg/m^3)
  contact:
    kappa: 1.0e+4         # k_n/sigma_yy: rigid limit (see the kappa probes)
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
    blocks: 5             # block averages for standard errors
  width: 20               # L/d (paper: 200)
  height: 20              # H/d between the walls' mean heights (paper: 15 000 grains / 200 d ~ 90 d)
  wall_thickness: 3       # glued layers 3 d thick, as in the paper
  pressure: 50.0          # sigma_yy (Pa)
  compression:            # RCP: isotropic frictionless compression of periodic samples
    start: 0.4            # random start at nu = 0.4
    strain: 4.0e-3        # largest linear strain per stage
    fine: 0.5             # smallest strain per stage x kappa
    relax: 10             # relaxation cycle (t_c)
    cycles: 20            # most cycles per stage
    stop: 2.0             # up to p = 2 sigma_yy
    max_stages: 3000      # give up (error) after this many stages
  rcp:
    samples: 3            # independent samples
    grains: 400           # grains per sample (~ the shear cell's)
    relax_cycles: [10, 100]   # t_c per quench cycle: 10 -> nu_RCP 0.839, 100 -> 0.843 (docs/s2.md)
  inertial_numbers: [0.25, 0.18, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001]   # nominal I (paper: 6.2e-6 ... 0.25; bulk I at 0.18 ~ the paper's table-1 0.19)
  strain: 4.0             # shear strain per run (paper: 4 at small I ... 50 at large I)
  min_time: 400           # and at least 400 tau per run (strain 100 at I = 0.25: large-I stresses fluctuate)
  samples: 400            # series samples per run
  snapshots: 40           # snapshots with contacts per run
  continued:              # the quasistatic end: runs from the sheared end state of the run above (I = 1e-3)
    inertial_numbers: [3.0e-4, 1.0e-4]   # its start-up transient is then short (docs/s2.md)
    strain: 1.0           # strain per continued run
    kappas: [3.0e+4]      # rigid-limit repeat of the lowest, whose z* the isostatic row reports (470 s; 1e5: 950 s and the same z*, docs/s2.md)
  probe:                  # stability: one parameter varied at a time from the values above
    inertial_number: 0.01 # nominal I of the probes
    strain: 8.0           # strain per probe (mu at I = 0.01 wanders by +-0.02 over strain units: long windows)
    kappas: [1.0e+2, 1.0e+3, 1.0e+4, 1.0e+5]
    n_cs: [2, 3, 5, 10, 50]           # n_c = 2 is refused by the engine (dt >= t_c/2)
    restitutions: [0.01, 0.2]

split_bottom:             # scene S3: the 3D split-bottom ring shear cell (seed 001; docs/split_bottom.md)
  enabled: true
  threads: 1              # one thread per run, the runs side by side
  cell:
    inner_radius: 0.04    # m: the paper's 0.0147 moved out inside the static zone (the band does not move)
    slit_radius: 0.085
    outer_radius: 0.110
    filling_height: 0.04  # H (m): ~3 600 grains in the 9.6 deg wedge
    wedge_angle: null     # the smallest the engine allows at R_i (9.6 deg)
  grains: {diameter: 2.2e-3, size_ratio: 2.0, density: 2000.0}
  contact: {kn: 100.0, restitution: 0.5, mu: 0.0, kt_ratio: 0.2857142857142857}
  gravity: 10.0
  frequency: 0.05         # 1/s: five times the paper's, still slow (docs/split_bottom.md: I ~ 5e-3 in the band)
  walls: {bottom_coverage: 0.45, side_coverage: 0.2}
  integration: {n_c: 25, skin: 0.2, max_overlap: 0.1}
  packing: {solid_fraction: 0.65, loose_fraction: 0.35, ke_threshold: 1.0e-5, check_every: 0.02, max_time: 3.0, max_overlap: 0.25}
  shear: {turns: 0.6, series_per_turn: 2000, snapshots_per_turn: 200, max_overlap: 0.3}
  probes:                 # the same 0.6 turns: twice the rate, then twice the wedge at that rate
    f0.1: {frequency: 0.1}
    f0.1_wedge2: {frequency: 0.1, wedge_factor: 2}
  coarse_grain: {kernel: gaussian, width: 1.0, dr: 0.0025, dz: 0.0028, window_turns: 0.254, blocks: 5}
  analysis:
    surface_depth: 2.0
    surface_dr: 0.0025
    min_pressure: 100.0
    anisotropy: {bins_per_decade: 4, quantile: 0.1, min_points: 8}
    kernel_widths: [0.5, 1.0, 2.0]
    kernel_every: 2
    torque_width: 0.1     # d: the torque through r = R_s peaks at the slit within a grain

rheometer:                # homogeneous simple shear at fixed p of the other scenes' grains (seed 000's element test)
  enabled: true           # build its figures and tables in `rule all`
  threads: 1              # one thread per run, two runs at once (boxes of 400 grains)
  materials:              # the grains and contact law of these scenes (2D: k_n = kappa P, p* = p/k_n; 3D: p* = p d/k_n)
    inertial_shear:       # S2's frictionless disks: the full grid
      pressures: [1.0e-2, 1.0e-3, 1.0e-4]                    # softest first (each level starts from the one above)
      inertial_numbers: [0.3, 0.2, 0.1, 0.03, 0.01, 0.003]   # largest first (each run continues the one above)
      # (the slow stiff corner, p* = 1e-4 at I = 0.003, takes 4e5 steps per strain unit: capped by max_particle_steps)
    plane_shear:          # S1's frictional disks: S1's own p* (1/kappa) over S1's I range, and a softer level
      pressures: [1.0e-3, 1.0e-4]
      inertial_numbers: [0.3, 0.2, 0.1, 0.03]
    split_bottom_mu0.01:  # seed 000's spheres: S3's grains with seed 000's mu_p = 0.01 (3D, p* = p d/k_n)
      scene: split_bottom
      contact: {mu: 0.01}
      pressures: [1.0e-1, 1.0e-2, 1.0e-3]
      inertial_numbers: [0.3, 0.2, 0.1, 0.03, 0.01, 0.003]
      grains: 400         # L ~ 7 d (3D)
      start_fraction: 0.3 # 3D RSA reaches ~0.38
    split_bottom:         # S3's own frictionless spheres at the band's p* (~5e-3): its consistency check
      pressures: [5.0e-3]
      inertial_numbers: [0.3, 0.2, 0.1, 0.03, 0.01, 0.003]
      grains: 400
      start_fraction: 0.3
  grains: 400             # grains per box (L ~ 20 d)
  start_fraction: 0.5     # loose random start of each material's first run
  max_overlap: 0.3        # guard (fraction of d): soft levels overlap more than the other scenes
  servo: {gain: 0.5, every: 20, limit: 0.2}   # barostat: d ln L_y = 0.5 (sigma_yy - p)/k_n every 20 steps
  precision:              # each run stops once sigma(mu)/mu is reached after its detected transient
    target: 0.01          # at I >= 0.01
    slow_target: 0.02     # below
    slow_below: 0.01
    min_window: 3.0       # strain units of steady window at least
    max_strain: 40.0      # and at most 40 strain units
    max_particle_steps: 6.0e+8   # or 6e8 particle-steps (the stiff slow corner: its error is then as measured)
  samples_per_strain: 50  # series samples per strain unit
  snapshots_per_strain: 1 # snapshots with contacts per strain unit
  blocks: 8               # block averages for standard errors
  coarse_grain:           # the velocity profile across the box (homogeneity check)
    kernel: gaussian
    width: 1.0
    spacing: 0.5
    steady_from: 0.5
    blocks: 5
  probes:                 # the result must not depend on the box size or the barostat beyond its error
    material: inertial_shear
    pstar: 1.0e-3
    inertial: 0.03
    variants:
      N200: {grains: 200}
      N800: {grains: 800}
      gain0.2: {gain: 0.2}
      every80: {every: 80}

polygon_shear:            # scene S2b: S2's cell and protocol with frictionless regular pentagons (seed 004; docs/s2b.md)
  enabled: true           # build its figures and tables in `rule all`
  threads: 1              # one thread per run
  grains:
    shape: pentagon       # regular pentagons, rotating (the per-vertex contact law)
    diameter: 1.0e-3      # mean circumscribed diameter d (m); D in [D_min, 2 D_min], equal area per class
    size_ratio: 2.0       # D_max/D_min
    density: 2210.0       # rho (kg/m^3)
  contact:
    kappa: 1.0e+4         # k_n/sigma_yy, as S2 (no kappa probe for pentagons yet: docs/s2b.md)
    restitution: 0.05     # as S2
  integration:
    n_c: 25               # dt = t_c/25 of the lightest pair at half its mass (engine: polygons)
    skin: 0.2             # Verlet skin (d)
    max_overlap: 0.1      # stability guard (fraction of d)
  coarse_grain:
    kernel: gaussian
    width: 0.5
    spacing: 0.5
    steady_from: 0.4
    blocks: 5
  width: 16               # L/d (S2: 20; pentagons cost ~4x disks per unit time and cell, docs/s2b.md)
  height: 16              # H/d (413 grains, 281 free)
  wall_thickness: 3       # glued layers of pentagons 3 d thick, as in the paper
  pressure: 50.0          # sigma_yy (Pa)
  compression:
    start: 0.4
    strain: 4.0e-3
    fine: 0.5
    relax: 10
    cycles: 20
    stop: 2.0
    max_stages: 3000
  rcp:
    samples: 2            # independent samples
    grains: 400           # ~ the cell's grains
    relax_cycles: [10, 30]   # two protocols (S2: 10 and 100 t_c; 100 does not fit the budget)
  inertial_numbers: [0.2, 0.1, 0.05, 0.02, 0.01, 0.005]   # nominal I (S2: nine from 0.25 to 1e-3)
  strain: 2.0             # shear strain per run (S2: 4)
  min_time: 100           # and at least 100 tau (S2: 400)
  samples: 200            # series samples per run
  snapshots: 30           # snapshots with contacts per run
  continued:              # the quasistatic end, from the sheared end state of the run above
    inertial_numbers: [2.0e-3, 1.0e-3]
    strain: 0.5           # strain per continued run
    kappas: []            # no rigid-limit repeat (left: docs/s2b.md)
  probe:                  # the rigid limit, dt and e for pentagons at one I: one varied at a time from the above
    inertial_number: 0.01 # nominal I of the probes
    strain: 2.0           # strain per probe (S2: 8)
    kappas: [1.0e+3, 1.0e+5]
    n_cs: [50]
    restitutions: [0.2]
