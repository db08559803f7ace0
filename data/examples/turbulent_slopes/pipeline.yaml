# yaml-language-server: $schema=../../../pipeline.schema.json
# The worked example: the tunnel-dependent chain of ../../../pipeline.yaml (regression,
# AVL-ratio scaling, linearization, modes, polynomial chaos) on the synthetic data set of
# this directory, whose truth is truth.yaml. Paths are relative to this file; everything
# is published under results/ here (git-ignored).
#   cargo run --release -- run data/examples/turbulent_slopes/pipeline.yaml
results_dir: results
figures_dir: results/paper_figures

steps:
  dynamic_sweep:
    kind: dynamic_regression
    inputs:
      data: dynamic_reef_sweep.csv
    params:
      family: sweep
      section_intensity_max_pct: 6.0
      figure_cl_axis: []

  avl_scaling:
    kind: avl_scaling
    inputs:
      regression: dynamic_sweep.model
      avl: ../../avl/genmav.yaml
    params:
      # The trim state from these data: α0 where the fitted CM is zero at I = 0
      # (Eq 6-24), CL and CD there. It is an angle in degrees, so the slopes are
      # converted per radian; the other conventions are the physically consistent
      # ones, not those that reproduce the dissertation's Eq 6-38.
      trim: moment_trim
      slope_units: per_radian
      z_alpha_form: corrected
      x_alpha_form: corrected
      alpha_dot_coupling: as_printed
      # M = m·u0/(Q·S_ref) stays the GenMAV value: the example keeps its airframe.
      mass_time_s: 3.755191

  linearize:
    kind: linearize
    inputs:
      model: avl_scaling.model
    params:
      linearization_intensity_pct: 3.0

  modal_parametric:
    kind: modal_parametric
    inputs:
      quadratic: avl_scaling.model
      linear: linearize.model
    params:
      intensity_max_pct: 6.0
      nominal_intensity_pct: 3.0

  pc_expand:
    kind: pc_expand
    inputs:
      model: linearize.model
    params:
      intensity_mean_pct: 3.0
      intensity_std_pct: 1.0
      as_published: none
      locus_intensity_max_pct: 6.0
