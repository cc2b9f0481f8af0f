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
      packing_time: {type: number, exclusiveMinimum: 0, default: 0.5, description: "longest time of each packing phase (compression, frictionless settling, frictional relaxation) (s); each stops earlier once done"}
      velocities:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
        default: [0.5, 1.0, 1.5, 2.0, 2.5]
        description: "top-plate velocities V_s (m/s), one shear run each"
      duration: {type: number, exclusiveMinimum: 0, default: 2.0, description: "simulated shear time per run (s)"}
      series_every: {type: integer, minimum: 1, default: 200, description: "steps between cheap series samples"}
      snapshot_every: {type: integer, minimum: 1, default: 2000, description: "steps between snapshots with contacts"}
