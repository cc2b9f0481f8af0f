$schema: "https://json-schema.org/draft/2020-12/schema"
title: micromacro study configuration
description: >
  Validated at load by micromacro.config (called from the Snakefile). Every key has a
  description and a default; unknown keys are errors, so a typo stops the workflow with
  the key's name.
type: object
additionalProperties: false
$defs:
  grains:
    type: object
    additionalProperties: false
    description: Grain population.
    default: {}
    properties:
      diameter: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "mean grain diameter d (m)"}
      polydispersity: {type: number, minimum: 0, maximum: 0.5, default: 0.2, description: "diameters uniform in d(1 +- p)"}
      density: {type: number, exclusiveMinimum: 0, default: 2210.0, description: "material density rho (kg/m^3; 2D mass per unit thickness rho*pi*r^2)"}
  contact:
    type: object
    additionalProperties: false
    description: Linear spring-dashpot contact with Coulomb friction (issue 3).
    default: {}
    properties:
      kappa: {type: number, minimum: 10, default: 1.0e+4, description: "stiffness level k_n/(P d^(D-2)): 1/p*, the softness group"}
      kt_ratio: {type: number, minimum: 0, maximum: 1, default: 0.5, description: "k_t/k_n"}
      mu: {type: number, minimum: 0, default: 0.4, description: "Coulomb friction coefficient mu_c (particle-particle and particle-wall)"}
      restitution: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1, description: "normal restitution coefficient e of a binary collision"}
  integration:
    type: object
    additionalProperties: false
    description: Time step and neighbour list.
    default: {}
    properties:
      n_c: {type: number, minimum: 5, default: 50, description: "time step dt = t_c/n_c (t_c: collision time of the lightest pair)"}
      skin: {type: number, exclusiveMinimum: 0, default: 0.2, description: "Verlet skin in units of d"}
      max_overlap: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.1, description: "stability guard: largest overlap allowed, fraction of the pair's mean diameter"}
  coarse_grain:
    type: object
    additionalProperties: false
    description: Coarse-graining of the steady window (issue 4).
    default: {}
    properties:
      kernel: {enum: [gaussian, lucy, heaviside], default: gaussian, description: "coarse-graining kernel"}
      width: {type: number, exclusiveMinimum: 0, default: 1.0, description: "kernel width w in units of d (Gaussian: standard deviation, cut at 3w)"}
      spacing: {type: number, exclusiveMinimum: 0, default: 0.5, description: "profile grid spacing in units of d"}
      steady_from: {type: number, minimum: 0, exclusiveMaximum: 1, default: 0.5, description: "steady window starts at this fraction of the run"}
      blocks: {type: integer, minimum: 2, default: 5, description: "blocks for block-average standard errors"}
  seed004_contact:
    type: object
    additionalProperties: false
    description: Frictionless linear spring-dashpot in its rigid limit.
    default: {}
    properties:
      kappa: {type: number, minimum: 10, default: 1.0e+4, description: "k_n/sigma_yy (rigid limit: results independent of it)"}
      restitution: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.05, description: "restitution e of a binary collision (the paper's e = 0 realised by a dashpot at 0.69 of critical)"}
  seed004_compression:
    type: object
    additionalProperties: false
    description: Isotropic frictionless compression of doubly periodic samples (the RCP measurement).
    default: {}
    properties:
      start: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.4, description: "solid fraction of the random start"}
      strain: {type: number, exclusiveMinimum: 0, default: 4.0e-3, description: "largest linear strain per stage"}
      fine: {type: number, exclusiveMinimum: 0, default: 0.5, description: "smallest strain per stage, times kappa"}
      relax: {type: number, exclusiveMinimum: 0, default: 10, description: "length of each relaxation cycle (collision times t_c)"}
      cycles: {type: integer, minimum: 1, default: 20, description: "most relaxation cycles per stage"}
      stop: {type: number, exclusiveMinimum: 1, default: 2.0, description: "stop at this pressure (units of sigma_yy)"}
      max_stages: {type: integer, minimum: 1, default: 3000, description: "most stages before giving up (error)"}
  seed004_rcp:
    type: object
    additionalProperties: false
    description: Random close packing samples.
    default: {}
    properties:
      samples: {type: integer, minimum: 1, default: 3, description: "independent samples"}
      relax_cycles:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
        default: [10, 100]
        description: "relaxation cycle lengths (t_c) of the compression, one protocol each (the same samples); the RCP is protocol-dependent and their spread is part of its uncertainty"
      grains: {type: integer, minimum: 16, default: 400, description: "grains per sample"}
  seed004_continued:
    type: object
    additionalProperties: false
    description: "Runs below the sweep's lowest I that start from the sheared end state of the next higher I (shorter start-up, so the quasistatic limit is reachable)."
    default: {}
    properties:
      inertial_numbers:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        default: []
        description: "nominal I, each below the sweep's lowest, in decreasing order; each continues the run above it"
      strain: {type: number, exclusiveMinimum: 0, default: 1.0, description: "shear strain of each continued run"}
      kappas:
        type: array
        items: {type: number, minimum: 10}
        default: []
        description: "stiffer kappa values at which the lowest continued run is repeated from its start (the rigid-limit check of z*, mu, nu at the quasistatic end)"
  seed004_probe:
    type: object
    additionalProperties: false
    description: "Stability study at one I: runs varying one of kappa, n_c, e from the defaults."
    default: {}
    properties:
      inertial_number: {type: number, exclusiveMinimum: 0, default: 0.02, description: "nominal I of every probe"}
      strain: {type: number, exclusiveMinimum: 0, default: 2.0, description: "strain of each probe"}
      kappas: {type: array, items: {type: number, minimum: 10}, default: [1.0e+2, 1.0e+3, 1.0e+4, 1.0e+5], description: "kappa values"}
      n_cs: {type: array, items: {type: number, exclusiveMinimum: 0}, default: [2, 3, 5, 10, 50], description: "dt = t_c/n_c values (n_c <= 2 is refused by the engine)"}
      restitutions: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1}, default: [0.01, 0.2], description: "restitution values"}
properties:
  seed:
    type: integer
    minimum: 0
    default: 20261212
    description: Master seed; every random draw of the study derives from it (numpy SeedSequence spawned per scene).
  threads:
    type: integer
    minimum: 1
    default: 2
    description: Threads per simulation rule (NUMBA_NUM_THREADS); results do not depend on it.
  work_chunks:
    type: integer
    minimum: 1
    maximum: 256
    default: 2
    description: "Work chunks of every shear run's parallel kernels (micromacro.kernels.work_chunks): a run uses at most this many threads; the bytes of its trajectory depend on this number, never on the threads it is given."
  plane_shear:
    type: object
    additionalProperties: false
    description: Scene S1, 2D plane shear of frictional disks between rough plates (seed 002).
    default: {}
    properties:
      enabled: {type: boolean, default: true, description: "build this scene's figures in rule all"}
      grains: {$ref: "#/$defs/grains"}
      contact: {$ref: "#/$defs/contact"}
      integration: {$ref: "#/$defs/integration"}
      coarse_grain: {$ref: "#/$defs/coarse_grain"}
      width: {type: number, minimum: 4, default: 40, description: "cell width L/d (periodic in x)"}
      height: {type: number, minimum: 4, default: 24, description: "target height H/d of the packing between the plates"}
      solid_fraction: {type: number, minimum: 0.3, maximum: 0.9, default: 0.84, description: "expected solid fraction, sets the number of grains N = phi L (H - pi d/4) / <pi r^2> (free area between the plate centre lines)"}
      pressure: {type: number, exclusiveMinimum: 0, default: 50.0, description: "normal stress P held by the top plate's servo (Pa, per unit thickness)"}
      servo_damping_ratio: {type: number, minimum: 0, default: 0.0, description: "damping of the top plate's height in units of its critical damping 2 sqrt(k_n L/H M) (0: a free plate under the load P L; docs/s1.md)"}
      packing_time: {type: number, exclusiveMinimum: 0, default: 0.5, description: "longest time of each packing phase (compression, frictionless settling, frictional relaxation) (s); each stops earlier once done"}
      velocities:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
        default: [0.5, 1.0, 1.5, 2.0, 2.5]
        description: "top-plate velocities V_s (m/s), one shear run each"
      transient_velocity: {type: number, exclusiveMinimum: 0, default: 0.5, description: "the V_s (m/s, one of velocities) whose transient figs. 2, 4-8 show (seed 002: 0.5)"}
      duration: {type: number, exclusiveMinimum: 0, default: 2.0, description: "simulated shear time per run (s)"}
      min_strain: {type: number, minimum: 0, default: 0.0, description: "and at least this nominal strain V t/H per run (slow plates run longer; cost variants run their own duration)"}
      series_every: {type: integer, minimum: 1, default: 200, description: "steps between cheap series samples"}
      cost:
        type: object
        additionalProperties: false
        description: "Speed-vs-accuracy runs (figure s1_cost_accuracy): each variant has its own packing and shear run at one V_s."
        default: {}
        properties:
          velocity: {type: number, exclusiveMinimum: 0, default: 0.5, description: "paper V_s (m/s) of the variant runs; must be one of velocities (the default run at it is the chart's reference point)"}
          variants:
            type: object
            description: "name -> overrides of this section: height, width (d), duration (s), kappa, n_c"
            default: {}
            additionalProperties:
              type: object
              additionalProperties: false
              properties:
                height: {type: number, minimum: 4, description: "H/d"}
                width: {type: number, minimum: 4, description: "L/d"}
                duration: {type: number, exclusiveMinimum: 0, description: "simulated shear time (s)"}
                kappa: {type: number, minimum: 10, description: "k_n/P"}
                n_c: {type: number, minimum: 5, description: "dt = t_c/n_c"}
      snapshot_every: {type: integer, minimum: 1, default: 2000, description: "steps between snapshots with contacts"}
  inertial_shear:
    type: object
    additionalProperties: false
    description: Scene S2, inertial plane shear of frictionless polydisperse disks between glued-grain walls (seed 004).
    default: {}
    properties:
      enabled: {type: boolean, default: true, description: "build this scene's figures and tables in rule all"}
      threads: {type: integer, minimum: 1, default: 1, description: "threads per S2 simulation rule: its cells of ~500 grains run fastest on one thread each, several rules at once"}
      grains:
        type: object
        additionalProperties: false
        description: "Grain population: equal area in every diameter class on [D_min, r D_min] (n(D) ~ D^-2)."
        default: {}
        properties:
          diameter: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "mean diameter d (m); D_min = d (r-1)/(r ln r)"}
          size_ratio: {type: number, exclusiveMinimum: 1, default: 2.0, description: "r = D_max/D_min"}
          density: {type: number, exclusiveMinimum: 0, default: 2210.0, description: "material density rho (kg/m^3; mass per unit thickness rho*pi*r^2)"}
      contact: {$ref: "#/$defs/seed004_contact"}
      integration: {$ref: "#/$defs/integration"}
      coarse_grain: {$ref: "#/$defs/coarse_grain"}
      width: {type: number, minimum: 4, default: 20, description: "cell width L/d (periodic in x)"}
      height: {type: number, minimum: 8, default: 20, description: "target H/d between the walls' mean heights"}
      wall_thickness: {type: number, exclusiveMinimum: 0, default: 3, description: "thickness of each glued wall layer (d)"}
      pressure: {type: number, exclusiveMinimum: 0, default: 50.0, description: "sigma_yy held by the top wall's servo (Pa, per unit thickness)"}
      compression: {$ref: "#/$defs/seed004_compression"}
      rcp: {$ref: "#/$defs/seed004_rcp"}
      inertial_numbers:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        default: [0.2, 0.1, 0.05, 0.02, 0.01, 0.005]
        description: "nominal I = (v_x/H) d sqrt(rho/sigma_yy), one shear run each"
      strain: {type: number, exclusiveMinimum: 0, default: 4.0, description: "shear strain of each run"}
      min_time: {type: number, minimum: 0, default: 100, description: "least simulated time of each run (tau = d sqrt(rho/sigma_yy))"}
      samples: {type: integer, minimum: 10, default: 400, description: "cheap series samples per run"}
      snapshots: {type: integer, minimum: 2, default: 40, description: "snapshots with contacts per run"}
      continued: {$ref: "#/$defs/seed004_continued"}
      probe: {$ref: "#/$defs/seed004_probe"}
  split_bottom:
    type: object
    additionalProperties: false
    description: "Scene S3: the 3D split-bottom ring shear cell (seed 001; docs/split_bottom.md), a periodic wedge of the ring, frictionless or weakly frictional spheres under gravity, the outer wall and the bottom beyond the slit rotating."
    default: {}
    properties:
      enabled: {type: boolean, default: true, description: "build this scene's figures and tables in rule all"}
      threads: {type: integer, minimum: 1, default: 1, description: "threads per split-bottom run (the runs run side by side)"}
      cell:
        type: object
        additionalProperties: false
        description: "The ring (m)"
        default: {}
        properties:
          inner_radius: {type: number, exclusiveMinimum: 0, default: 0.04, description: "inner wall R_i (paper 0.0147; moved outwards inside the static zone, docs/split_bottom.md)"}
          slit_radius: {type: number, exclusiveMinimum: 0, default: 0.085, description: "slit R_s between the still and the rotating bottom"}
          outer_radius: {type: number, exclusiveMinimum: 0, default: 0.110, description: "outer wall R_o"}
          filling_height: {type: number, exclusiveMinimum: 0, default: 0.04, description: "filling height H the number of grains is set for (the packing's own H is measured)"}
          wedge_angle: {type: [number, "null"], exclusiveMinimum: 0, default: null, description: "opening of the periodic wedge (rad); null: the smallest the engine allows at R_i"}
      grains:
        type: object
        additionalProperties: false
        default: {}
        description: "Spheres, diameters uniform in [d_min, d_max]"
        properties:
          diameter: {type: number, exclusiveMinimum: 0, default: 2.2e-3, description: "mean diameter d (m)"}
          size_ratio: {type: number, minimum: 1, default: 2.0, description: "d_max/d_min"}
          density: {type: number, exclusiveMinimum: 0, default: 2000.0, description: "material density (kg/m^3)"}
      contact:
        type: object
        additionalProperties: false
        default: {}
        description: "Linear spring-dashpot (micromacro.dem.ContactModel.linear)"
        properties:
          kn: {type: number, exclusiveMinimum: 0, default: 100.0, description: "normal stiffness k_n (N/m)"}
          restitution: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.5, description: "normal restitution e of the dashpot"}
          mu: {type: number, minimum: 0, default: 0.0, description: "Coulomb friction mu_p (seed 001: 0, seed 003: 0.01); 0 runs without rotation"}
          kt_ratio: {type: number, minimum: 0, maximum: 1, default: 0.2857142857142857, description: "k_t/k_n where mu_p > 0"}
      gravity: {type: number, exclusiveMinimum: 0, default: 10.0, description: "g along -z (m/s^2; seed 003's 10)"}
      frequency: {type: number, exclusiveMinimum: 0, default: 0.05, description: "rotation f of the outer parts (1/s; paper 0.01), Omega = 2 pi f"}
      walls:
        type: object
        additionalProperties: false
        default: {}
        description: "Walls of glued grains"
        properties:
          bottom_coverage: {type: number, exclusiveMinimum: 0, maximum: 0.9, default: 0.45, description: "projected area fraction of the bottom's glued layer"}
          side_coverage: {type: number, exclusiveMinimum: 0, maximum: 0.9, default: 0.2, description: "area fraction of the cylinders' glued grains"}
      integration:
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_c: {type: number, minimum: 5, default: 25, description: "dt = t_c/n_c (t_c of the lightest pair)"}
          skin: {type: number, exclusiveMinimum: 0, default: 0.2, description: "Verlet skin in units of d"}
          max_overlap: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.1, description: "default guard (fraction of a pair's mean diameter); the packing and the shear runs set their own"}
      packing:
        type: object
        additionalProperties: false
        default: {}
        description: "Pour and settle (split_bottom.scene.make_packing)"
        properties:
          solid_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.74, default: 0.65, description: "expected solid fraction that sets the number of grains for H"}
          loose_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.35, description: "solid fraction of the random loose start"}
          ke_threshold: {type: number, exclusiveMinimum: 0, default: 1.0e-5, description: "settled when E_kin per free grain < this times m g d"}
          check_every: {type: number, exclusiveMinimum: 0, default: 0.02, description: "simulated seconds between checks"}
          max_time: {type: number, exclusiveMinimum: 0, default: 3.0, description: "longest settling (s); an error beyond"}
          max_overlap: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.25, description: "guard while the grains land"}
      shear:
        type: object
        additionalProperties: false
        default: {}
        description: "The shear runs, measured in turns of the outer parts (the band is rate-independent in the slow regime)"
        properties:
          turns: {type: number, exclusiveMinimum: 0, default: 0.6, description: "turns of each run (seed 001: 50 s at 0.01/s, 0.5 turns)"}
          series_per_turn: {type: integer, minimum: 10, default: 2000, description: "series samples (torques, loads) per turn"}
          snapshots_per_turn: {type: integer, minimum: 2, default: 200, description: "snapshots per turn"}
          max_overlap: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.3, description: "guard of the shear runs (grains pinched at the slit reach 0.25)"}
      probes:
        type: object
        default: {}
        description: "name -> a run that differs from the main one: another frequency, or a wedge wedge_factor times as wide (its own packing)"
        additionalProperties:
          type: object
          additionalProperties: false
          minProperties: 1
          properties:
            frequency: {type: number, exclusiveMinimum: 0}
            wedge_factor: {type: number, minimum: 1}
      coarse_grain:
        type: object
        additionalProperties: false
        default: {}
        description: "Axisymmetric coarse-graining of the steady window (micromacro.cg.axisymmetric)"
        properties:
          kernel: {enum: [gaussian, lucy, heaviside], default: gaussian, description: "kernel"}
          width: {type: number, exclusiveMinimum: 0, default: 1.0, description: "kernel width w in units of d"}
          dr: {type: number, exclusiveMinimum: 0, default: 0.0025, description: "radial grid spacing (m; seed 001's cells)"}
          dz: {type: number, exclusiveMinimum: 0, default: 0.0028, description: "vertical grid spacing (m)"}
          window_turns: {type: number, exclusiveMinimum: 0, default: 0.254, description: "steady window: the last this many turns of each run (seed 001: 25.4 s at 0.01/s)"}
          steady_from: {type: number, minimum: 0, exclusiveMaximum: 1, default: 0.5, description: "filled at validation: 1 - window_turns/shear.turns"}
          blocks: {type: integer, minimum: 2, default: 5, description: "blocks for the standard errors"}
      analysis:
        type: object
        additionalProperties: false
        default: {}
        properties:
          surface_depth: {type: number, exclusiveMinimum: 0, default: 2.0, description: "surface band: grains within this many d of the surface"}
          surface_dr: {type: number, exclusiveMinimum: 0, default: 0.0025, description: "radial bins of the surface profile (m)"}
          min_pressure: {type: number, minimum: 0, default: 100.0, description: "cells with p below (Pa) left out of the stress analyses (seed 001)"}
          anisotropy:
            type: object
            additionalProperties: false
            default: {}
            description: "lower envelope of s_D against the shear path"
            properties:
              bins_per_decade: {type: integer, minimum: 1, default: 4, description: "logarithmic bins of l_gamma per decade"}
              quantile: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5, default: 0.1, description: "the envelope: this quantile of s_D per bin"}
              min_points: {type: integer, minimum: 3, default: 8, description: "least cells per bin"}
          kernel_widths: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0}, default: [0.5, 1.0, 2.0], description: "kernel widths (d) of the kernel-width study of the main run"}
          kernel_every: {type: integer, minimum: 1, default: 2, description: "the kernel-width study uses every this-many-th snapshot of the window"}
          torque_width: {type: number, exclusiveMinimum: 0, default: 0.1, description: "kernel width (d) of the torque through the cylinder r = R_s of the coarse-grained stress (the torque peaks at the slit within a grain)"}
  rheometer:
    type: object
    additionalProperties: false
    description: "Homogeneous simple shear at fixed normal stress in a Lees-Edwards box (seed 000's element test): mu(I, p*) and phi(I, p*) of the grains of other scenes."
    default: {}
    properties:
      enabled: {type: boolean, default: true, description: "build this scene's figures and tables in rule all"}
      threads: {type: integer, minimum: 1, default: 1, description: "threads per rheometer run (boxes of a few hundred grains run fastest on one thread, several runs at once)"}
      materials:
        type: object
        description: "material name -> its grid: the grains and contact law of a scene (its grains, contact, integration and, in 2D, pressure keys: k_n = kappa P in S1 and S2, k_n in the split-bottom cell) sheared at each (p*, I)"
        default: {}
        propertyNames: {pattern: "^[a-z][a-z0-9_.]*$"}
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            scene: {enum: [plane_shear, inertial_shear, split_bottom], description: "the scene whose grains these are (default: the material's name)"}
            contact:
              type: object
              additionalProperties: false
              default: {}
              description: "contact values that differ from the scene's (a variant: the same grains with another particle friction)"
              properties:
                mu: {type: number, minimum: 0}
            grains: {type: integer, minimum: 16, description: "grains per box for this material (default: the section's grains)"}
            start_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.55, description: "solid fraction of this material's loose start (default: the section's; 3D RSA reaches about 0.38)"}
            pressures:
              type: array
              minItems: 1
              items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
              description: "p* = p/k_n (2D) or p <D>/k_n (3D), softest first: the first run of each level continues the level before it"
            inertial_numbers:
              type: array
              minItems: 1
              items: {type: number, exclusiveMinimum: 0, maximum: 1}
              description: "nominal I, largest first: each run continues the one before it"
            leave_out:
              type: array
              default: []
              items: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}}
              description: "[p*, I] points of the grid not run (the slow, stiff corner: cost); each must end its chain"
            properties:
              type: object
              description: "filled at validation from the named scene's section (grains, contact, integration, pressure); a value given here is replaced"
          required: [pressures, inertial_numbers]
      grains: {type: integer, minimum: 16, default: 400, description: "grains per box"}
      start_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.55, default: 0.5, description: "solid fraction of the loose random start of a material's first run"}
      max_overlap: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.3, description: "stability guard: largest overlap allowed, fraction of the pair's mean diameter (soft p* needs more than the other scenes' 0.1)"}
      servo:
        type: object
        additionalProperties: false
        description: "Barostat on sigma_yy (micromacro.dem.barostat): d ln L_y = gain (sigma_yy - p)/k_n per update, the box boundary at most limit * max(sqrt(p/rho), U) fast"
        default: {}
        properties:
          gain: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.5, description: "fraction of the affine correction applied per update"}
          every: {type: integer, minimum: 1, default: 20, description: "steps between updates"}
          limit: {type: number, exclusiveMinimum: 0, default: 0.2, description: "speed limit of the box boundary, in units of max(sqrt(p/rho), U)"}
      precision:
        type: object
        additionalProperties: false
        description: "A run stops once the standard error of mu after its detected transient is at most this fraction of mu (or at max_strain)"
        default: {}
        properties:
          target: {type: number, exclusiveMinimum: 0, default: 0.01, description: "relative standard error of mu at I >= slow_below"}
          slow_target: {type: number, exclusiveMinimum: 0, default: 0.02, description: "relative standard error of mu at I < slow_below"}
          slow_below: {type: number, exclusiveMinimum: 0, default: 0.01, description: "I below which slow_target applies"}
          min_window: {type: number, exclusiveMinimum: 0, default: 3.0, description: "least strain of the steady window"}
          max_strain: {type: number, exclusiveMinimum: 0, default: 40.0, description: "longest run (strain units)"}
          max_particle_steps: {type: number, exclusiveMinimum: 0, default: 2.0e+9, description: "longest run (particle-steps): caps the slow, stiff runs, whose error is then reported as it is"}
      samples_per_strain: {type: integer, minimum: 5, default: 50, description: "series samples per strain unit"}
      snapshots_per_strain: {type: number, exclusiveMinimum: 0, default: 1.0, description: "snapshots with contacts per strain unit (fabric, z*)"}
      blocks: {type: integer, minimum: 2, default: 8, description: "blocks for block-average standard errors"}
      coarse_grain: {$ref: "#/$defs/coarse_grain"}
      probes:
        type: object
        additionalProperties: false
        description: "One grid point rerun with the barostat's gain or cadence or the box size changed: the result must not depend on them beyond its error"
        default: {}
        properties:
          material: {type: string, default: inertial_shear, description: "material of the probes (one of materials)"}
          pstar: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "p* of the probes (one of the material's pressures)"}
          inertial: {type: number, exclusiveMinimum: 0, default: 0.03, description: "I of the probes (one of the material's inertial numbers)"}
          variants:
            type: object
            default: {}
            description: "name -> what differs from the grid point's run: gain, every (servo; from the same start) or grains (a box of that size from its own loose start)"
            additionalProperties:
              type: object
              additionalProperties: false
              minProperties: 1
              properties:
                gain: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
                every: {type: integer, minimum: 1}
                grains: {type: integer, minimum: 16}
  polygon_shear:
    type: object
    additionalProperties: false
    description: "Scene S2b, inertial plane shear of frictionless regular pentagons between glued-grain walls (seed 004): S2's cell and protocol (docs/s2b.md)."
    default: {}
    properties:
      enabled: {type: boolean, default: true, description: "build this scene's figures and tables in rule all"}
      threads: {type: integer, minimum: 1, default: 1, description: "threads per S2b simulation rule"}
      grains:
        type: object
        additionalProperties: false
        description: "Grain population: regular polygons of circumscribed diameters with equal area in every class on [D_min, r D_min]."
        default: {}
        properties:
          shape: {enum: [pentagon, disk], default: pentagon, description: "grain shape: regular pentagons (rotating; the per-vertex law) or disks (S2's)"}
          diameter: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "mean circumscribed diameter d (m); D_min = d (r-1)/(r ln r)"}
          size_ratio: {type: number, exclusiveMinimum: 1, default: 2.0, description: "r = D_max/D_min (circumscribed diameters)"}
          density: {type: number, exclusiveMinimum: 0, default: 2210.0, description: "material density rho (kg/m^3; mass per unit thickness rho * polygon area)"}
      contact: {$ref: "#/$defs/seed004_contact"}
      integration: {$ref: "#/$defs/integration"}
      coarse_grain: {$ref: "#/$defs/coarse_grain"}
      width: {type: number, minimum: 4, default: 16, description: "cell width L/d (periodic in x)"}
      height: {type: number, minimum: 8, default: 16, description: "target H/d between the walls' mean heights"}
      wall_thickness: {type: number, exclusiveMinimum: 0, default: 3, description: "thickness of each glued wall layer (d)"}
      pressure: {type: number, exclusiveMinimum: 0, default: 50.0, description: "sigma_yy held by the top wall's servo (Pa, per unit thickness)"}
      compression: {$ref: "#/$defs/seed004_compression"}
      rcp: {$ref: "#/$defs/seed004_rcp"}
      inertial_numbers:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        default: [0.2, 0.1, 0.03, 0.01]
        description: "nominal I = (v_x/H) d sqrt(rho/sigma_yy), one shear run each"
      strain: {type: number, exclusiveMinimum: 0, default: 2.0, description: "shear strain of each run"}
      min_time: {type: number, minimum: 0, default: 100, description: "least simulated time of each run (tau = d sqrt(rho/sigma_yy))"}
      samples: {type: integer, minimum: 10, default: 200, description: "cheap series samples per run"}
      snapshots: {type: integer, minimum: 2, default: 30, description: "snapshots with contacts per run"}
      continued: {$ref: "#/$defs/seed004_continued"}
      probe: {$ref: "#/$defs/seed004_probe"}
