# The known truth of the worked example `turbulent_slopes`: a sweep-family data set
# whose turbulence changes the lift and moment slopes (an α·I term in CL and CM),
# with no α·Λ term, tested at five intensities in an unbalanced 35-run design.
# `mavpc generate-example data/examples/turbulent_slopes` writes `output` from it;
# data/examples/README.md describes every key.
title: "Worked example turbulent_slopes: sweep family, I = 0...6 % in five levels, 35 runs (half fraction + faces + centre + extra intensities + replicates)"
family: sweep
output: dynamic_reef_sweep.csv
seed: 15
# sigma of the noise, orthogonal to the full quadratic model
noise: {CL: 0.003, CD: 0.0003, CM: 0.002}
flow:
  airspeed_m_s: 13.0
  air_density_kg_m3: 1.225
  reference_area_m2: 0.0775
  reference_chord_m: 0.127
# low, middle, high of every factor of the family (natural units)
levels:
  alpha_deg: [-8, 0, 8]
  sweep_le_deg: [0, 15, 30]
  alpha_dot_deg_s: [0, 10, 20]
  theta_dot_deg_s: [-20, -10, 0]
  turbulence_intensity_pct: [0, 3, 6]
# which grid gives which intensity (the `grid` column)
grids:
  none: [0]
  grid1: [1.5, 3]
  grid2: [4.5, 6]
design:
  factorial: half        # 16 runs, the sign of I the product of the other four
  face_points: true      # 10 runs
  center_runs: 2
  extra_runs:            # two further intensities, at the low and high α
    - {turbulence_intensity_pct: 1.5, alpha_deg: -8}
    - {turbulence_intensity_pct: 1.5, alpha_deg: 8}
    - {turbulence_intensity_pct: 4.5, alpha_deg: -8}
    - {turbulence_intensity_pct: 4.5, alpha_deg: 8}
  replicates: [5, 21, 27]  # a factorial, a face and a centre run once more
# natural units: per deg (a, L), per deg/s (ad, td), per % (I)
coefficients:
  CL: {"1": 0.55, a: 0.08, a^2: -0.0006, L: -0.003, ad: 0.006, td: 0.005, I: 0.06, a*I: 0.004, I^2: -0.008}
  CD: {"1": 0.03, a: 0.002, a^2: 0.001, L: 0.0002, ad: 0.0001, td: 0.00008, I: 0.0015}
  CM: {"1": 0.03, a: -0.012, L: -0.0015, ad: -0.004, td: -0.006, I: 0.003, a*I: -0.001}
