$schema: "https://json-schema.org/draft/2020-12/schema"
description: settings of the sepipe workflow (workflow/pipeline.yaml; a --configfile may override them)
type: object
additionalProperties: false
properties:
  presets:
    description: constants presets (conf/constants/<name>.yaml) to reproduce
    type: array
    items: {type: string, pattern: "^[A-Za-z0-9_]+$"}
    minItems: 1
    uniqueItems: true
  design_presets:
    description: presets drawn in the chapter-2 design figures (a subset of presets)
    type: array
    items: {type: string}
  cases:
    description: cases (conf/case/<name>.yaml) to run under every preset
    type: array
    items: {type: string, pattern: "^[A-Za-z0-9_]+$"}
    minItems: 1
    uniqueItems: true
  overrides:
    description: Hydra overrides appended to every simulation
    type: array
    items: {type: string}
    default: []
  sweep_values:
    description: case -> the sweep values to run (a subset of the case's sweep.values)
    type: [object, "null"]
    additionalProperties:
      type: array
      items: {type: [number, string]}
    default: {}
  analysis:
    type: object
    additionalProperties: false
    default: {}
    properties:
      convergence:
        type: object
        additionalProperties: false
        default: {}
        properties:
          fem_modes_elements:
            description: FEM meshes (elements per segment) of the convergence study's reference modes
            type: array
            items: {type: integer, minimum: 2}
            minItems: 1
            default: [3000, 6000]
          tol_pct:
            description: convergence threshold on the change from N-1 to N (percent)
            type: number
            exclusiveMinimum: 0
            default: 0.1
      climber_balance:
        type: object
        additionalProperties: false
        default: {}
        properties:
          positions_km:
            description: start, stop (inclusive), step of the climber positions (km, unstretched)
            type: array
            items: {type: number}
            minItems: 3
            maxItems: 3
            default: [1000.0, 96000.0, 1000.0]
          preset:
            type: string
            default: consistent
          n_elements:
            type: integer
            minimum: 2
            default: 500
      control_delay:
        description: the delayed tension loop converged in the resolution (issue 27, rule compute_control_delay)
        type: object
        additionalProperties: false
        default: {}
        properties:
          delays_s:
            description: sensor delays (s) of the converged growth table
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 1
            default: [0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0]
          mesh_max:
            description: the finest FEM mesh (elements per segment) of the delay table
            type: integer
            minimum: 8
            default: 20000
          fem_elements:
            description: FEM meshes of the growth-against-resolution table at 10 s
            type: array
            items: {type: integer, minimum: 2}
            default: [500, 1000, 2000, 4000]
          n_modes:
            description: assumed-modes N (sine basis) of the growth-against-resolution table at 10 s
            type: array
            items: {type: integer, minimum: 1}
            default: [24, 48, 96, 150]
      tides:
        description: "the tides study (issue 22, rule compute_tides): Pearson's taper-ratio claim and detuning"
        type: object
        additionalProperties: false
        default: {}
        properties:
          tapers:
            description: taper ratios A_m / A_0 (> 1), set through constants.char_height_km (eq. 2.12)
            type: array
            items: {type: number, exclusiveMinimum: 1}
            minItems: 2
            default: [1.5, 2.0, 2.5, 3.0, 4.0, 5.676, 8.0, 10.0, 12.0]
          resolutions:
            description: "legendre_log N of the frequency-domain response (two or more: the convergence check)"
            type: array
            items: {type: integer, minimum: 2}
            minItems: 2
            default: [8, 12]
          detuning:
            description: config key -> values of the out-of-plane pendulum's detuning table (K1 at the station)
            type: object
            additionalProperties:
              type: array
              items: {type: number}
            default:
              counterweight.scale: [0.8, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0]
              ribbon.length_km: [70000.0, 80000.0, 90000.0, 100000.0, 110000.0, 120000.0]
  studies:
    description: sepipe's studies beyond the thesis, each run under one preset (report/STUDIES.md)
    type: object
    additionalProperties: false
    default: {}
    properties:
      transit:
        description: moving climbers (issue 10, thesis 5.2)
        type: object
        additionalProperties: false
        default: {}
        properties:
          preset:
            type: string
            pattern: "^[A-Za-z0-9_]+$"
            default: thesis
          cases:
            description: transit cases (conf/case/<name>.yaml); the figures use those named transit_*
            type: array
            items: {type: string, pattern: "^[A-Za-z0-9_]+$"}
            uniqueItems: true
            default: [transit_speed, transit_mass, transit_upper, transit_departure, transit_pair]
          overrides:
            description: Hydra overrides appended to the study's simulations (after the global ones)
            type: array
            items: {type: string}
            default: []
      control:
        description: oscillation control at the anchor and the counterweight (issue 11, Edwards' claim)
        type: object
        additionalProperties: false
        default: {}
        properties:
          preset:
            type: string
            pattern: "^[A-Za-z0-9_]+$"
            default: consistent
          cases:
            description: control cases (conf/case/<name>.yaml); the first one's model gives the gain locus
            type: array
            items: {type: string, pattern: "^[A-Za-z0-9_]+$"}
            uniqueItems: true
            minItems: 1
            default: [control_offset, control_counterweight, control_transit]
          overrides:
            description: Hydra overrides appended to the study's simulations (after the global ones)
            type: array
            items: {type: string}
            default: []
          case_overrides:
            description: per case, Hydra overrides appended after the study's (e.g. a shorter trip for one case)
            type: object
            additionalProperties:
              type: array
              items: {type: string}
            default: {}
      tides:
        description: "the Moon's and the Sun's tides (issue 22): the month run and the taper-ratio study's ribbon"
        type: object
        additionalProperties: false
        default: {}
        properties:
          preset:
            type: string
            pattern: "^[A-Za-z0-9_]+$"
            default: earth
          cases:
            description: tides cases (conf/case/<name>.yaml); the first one's ribbon is the study's
            type: array
            items: {type: string, pattern: "^[A-Za-z0-9_]+$"}
            uniqueItems: true
            minItems: 1
            default: [tides_month]
          overrides:
            description: Hydra overrides appended to the study's simulations (after the global ones)
            type: array
            items: {type: string}
            default: []
          case_overrides:
            description: per case, Hydra overrides appended after the study's
            type: object
            additionalProperties:
              type: array
              items: {type: string}
            default: {}
      planar:
        description: "the ribbon in the equatorial plane (issue 12): libration, Coriolis force of climbers"
        type: object
        additionalProperties: false
        default: {}
        properties:
          preset:
            type: string
            pattern: "^[A-Za-z0-9_]+$"
            default: consistent
          cases:
            description: planar cases (conf/case/<name>.yaml); the first one's ribbon gives the mode tables
            type: array
            items: {type: string, pattern: "^[A-Za-z0-9_]+$"}
            uniqueItems: true
            minItems: 1
            default: [planar_convergence, planar_transit_time, planar_transit_mass, planar_pair,
                      planar_station_mass, planar_counterweight]
          overrides:
            description: Hydra overrides appended to the study's simulations (after the global ones)
            type: array
            items: {type: string}
            default: []
          case_overrides:
            description: per case, Hydra overrides appended after the study's (e.g. a shorter trip for one case)
            type: object
            additionalProperties:
              type: array
              items: {type: string}
            default: {}
required: [presets, cases]
