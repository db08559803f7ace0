# yaml-language-server: $schema=pipeline.schema.json
# The mavpc pipeline: every figure and table of Roberts (2012) and Case (1967).
# `mavpc steps KIND` documents each step kind's inputs, parameters and artifacts;
# `mavpc dag` draws the graph. Paths are relative to this file.

steps:
  # Chapter 4: wind-tunnel testing -------------------------------------------
  static_tunnel:
    kind: static_tunnel
    inputs:
      data: data/tunnel/static_rmit.csv

  dynamic_sweep:
    kind: dynamic_regression
    inputs:
      data: data/tunnel/dynamic_reef_sweep.csv
    params:
      family: sweep
      intensity_table: true

  dynamic_dihedral:
    kind: dynamic_regression
    inputs:
      data: data/tunnel/dynamic_reef_dihedral.csv
    params:
      family: dihedral
      figure_cm_axis: [-0.45, 0.0]

  # Chapter 6: aircraft model parametric in turbulence ------------------------
  avl_scaling:
    kind: avl_scaling
    inputs:
      regression: dynamic_sweep.model
      avl: data/avl/genmav.yaml
    params:
      # The trim state is not printed in the dissertation. These five values are
      # calibrated against the publication (minimax fit to the printed digits of
      # Eq 6-38 and Eq 6-40), not derived; `trim: a_priori` derives them instead.
      trim: calibrated
      trim_alpha_rad: 0.195446
      mass_time_s: 3.755191
      trim_lift_coefficient: 0.671178
      trim_drag_coefficient: 0.021956
      trim_pitching_moment_coefficient: -0.225770
      derivative_alpha_rad: 0.0
      # Conventions that reproduce Eq 6-38 (the printed formulas with their
      # slips, and the CM_α̇ coupling reversed); each has a physically consistent
      # alternative (`mavpc steps avl_scaling`).
      slope_units: natural_as_is
      z_alpha_form: thesis
      x_alpha_form: thesis
      alpha_dot_coupling: pitch_reversed
      trim_velocity: body_components

  linearize:
    kind: linearize
    inputs:
      model: avl_scaling.model
    params:
      linearization_intensity_pct: 3.5

  modal_parametric:
    kind: modal_parametric
    inputs:
      quadratic: avl_scaling.model
      linear: linearize.model
    params:
      intensity_min_pct: 0.0
      intensity_max_pct: 10.0
      intensity_step_pct: 0.01
      nominal_intensity_pct: 3.5
      flight_speed_m_s: 13.0

  # Chapter 5 and Section 6.5: polynomial chaos ---------------------------------
  pc_expand:
    kind: pc_expand
    inputs:
      model: linearize.model
    params:
      # Table 6-5 lists the dissertation's modes 10 and 11 (its eigen-solver's
      # order); by their printed frequencies (Table 6-3) they are our modes 11 and 9.
      table_6_5_modes: [11, 9]

  pc_convergence:
    kind: pc_convergence
    inputs:
      expansion: pc_expand.expansion

  pc_simulate:
    kind: pc_simulate
    inputs:
      expansion: pc_expand.expansion

  pc_monte_carlo:
    kind: pc_monte_carlo
    inputs:
      expansion: pc_expand.expansion

  # Case (1967): CL-coupled lateral response in turbulence -------------------
  case1967_model:
    kind: case1967_model
    inputs:
      aircraft: data/case1967/aircraft.yaml

  case1967_runs:
    kind: case1967_runs
    inputs:
      model: case1967_model.model
    params:
      pg_levels: [spectral, table_iv]

  # Case's machinery on the dissertation's model (Sec 6.5 check, Sec 9.2) ------
  genmav_turbulence_mc:
    kind: genmav_turbulence_mc
    inputs:
      model: linearize.model

  # Chapters 7–8: LQR tracking control and stochastic path evaluation --------
  lateral_model:
    kind: lateral_model
    inputs:
      model: linearize.model
      avl: data/avl/genmav.yaml

  lqr:
    kind: lqr
    inputs:
      vehicle: lateral_model.vehicle

  ch7_demo:
    kind: path_evaluation
    inputs:
      mission: data/missions/ch7_demo.yaml
    params:
      example: chapter7_demo

  ch7_demo_monte_carlo:
    kind: path_monte_carlo
    inputs:
      mission: data/missions/ch7_demo.yaml
      evaluation: ch7_demo.evaluation
    params:
      example: chapter7_demo

  collision:
    kind: path_evaluation
    inputs:
      mission: data/missions/collision.yaml
      controller: lqr.controller
    params:
      example: collision

  collision_monte_carlo:
    kind: path_monte_carlo
    inputs:
      mission: data/missions/collision.yaml
      evaluation: collision.evaluation
      controller: lqr.controller
    params:
      example: collision

  sensing:
    kind: path_evaluation
    inputs:
      mission: data/missions/sensing.yaml
      controller: lqr.controller
    params:
      example: sensing

  sensing_monte_carlo:
    kind: path_monte_carlo
    inputs:
      mission: data/missions/sensing.yaml
      evaluation: sensing.evaluation
      controller: lqr.controller
    params:
      example: sensing

  # The reproduction report: every artifact beside the publications -----------
  report:
    kind: report
    inputs:
      artifacts: [static_tunnel.*, dynamic_sweep.*, dynamic_dihedral.*, avl_scaling.*, linearize.*, modal_parametric.*, pc_expand.*, pc_convergence.*, pc_simulate.*, pc_monte_carlo.*, case1967_model.*, case1967_runs.*, genmav_turbulence_mc.*, lateral_model.*, lqr.*, ch7_demo.*, ch7_demo_monte_carlo.*, collision.*, collision_monte_carlo.*, sensing.*, sensing_monte_carlo.*]
      published: data/published/*.yaml
