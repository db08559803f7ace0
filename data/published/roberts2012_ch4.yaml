# Roberts (2012), Chapter 4 "Wind Tunnel Testing": every published number, as printed
# (typos included). Format: data/published/README.md. OCR repairs (restored dots over
# α̇ and θ̇, restored degree signs) are listed in each entry's notes.
source: roberts2012
entries:
  # ------------------------------------------------------------------------------------
  # Section 4.1: static (RMIT) tests
  # ------------------------------------------------------------------------------------
  - id: prose_4_static_test_matrix
    kind: table
    title: Static test matrix and conditions (RMIT Industrial Wind Tunnel)
    location: Sec 4.1.1-4.1.2, pp. 50-52
    columns: [variable, level_1, level_2, level_3, level_4, level_5]
    rows:
      - ["alpha_deg", "-5", "0", "5", "10", "15"]
      - ["beta_deg", "0", "-3", "-6", "-9", null]
      - ["sweep_le_deg", "0", "10", null, null, null]
      - ["turbulence_intensity_pct", "1.2", "7.4", null, null, null]
      - ["airspeed_m_s", "8.3", null, null, null, null]
    notes: >-
      "5 angles of attack (-5, 0, 5, 10, 15) at 4 angles of sideslip (0, -3, -6, -9)" (p. 51);
      "swept (10 at leading edge) and unswept (0 at leading edge)" and "smooth flow at 1.2%
      turbulence and the turbulent flow testing at 7.4% turbulence" (p. 52); "average airspeed
      to 8.3 m/s" (p. 52). Degree signs lost in the OCR. Drift procedure (p. 52): 5-s
      measurement, 2-min measurement, 5-s measurement, turbine off, final 5-s measurement.

  - id: prose_4_geometry
    kind: values
    title: Geometry of the "Flash" EPP foam MAV wings (static tests)
    location: Sec 4.1.1, p. 51; Eq 4-14, p. 64
    values:
      span_m: {printed: "0.8", unit: m, quote: "Wingspan (0.8 m)"}
      wing_area_m2: {printed: "0.2", unit: m^2, quote: "wing area (0.2 m2)"}
      root_chord_m: {printed: "0.3", unit: m, quote: "root chord length (0.3 m)"}
      taper_ratio: {printed: "0.67", unit: "-", quote: "taper ratio (0.67)"}
      aspect_ratio: {printed: "0.8", unit: "-", quote: "and aspect ratio (0.8) are all held constant"}
      tip_chord_m: {printed: "0.2", unit: m, quote: "xMAC = sin(10) 0.8/2 (0.3 + 2*0.2)/(3(0.3 + 0.2)) (Eq 4-14)"}
      test_section_width_m: {printed: "2", unit: m, quote: "The IWT is a 2m x 3m closed jet, closed test section wind tunnel"}
      test_section_height_m: {printed: "3", unit: m, quote: "The IWT is a 2m x 3m closed jet"}
      grid_to_model_distance_m: {printed: "9", unit: m, quote: "9m from the grids"}
    notes: The tip chord is not stated in Sec 4.1.1; it is the value used in Eq 4-14.

  - id: fig_4_1
    kind: figure
    title: Turbulent setup in RMIT industrial wind tunnel
    location: Figure 4-1, p. 51
    content: photograph

  - id: fig_4_2
    kind: figure
    title: Test setup in RMIT industrial wind tunnel
    location: Figure 4-2, p. 52
    content: photograph

  - id: fig_4_3
    kind: figure
    title: Unswept wing model in smooth flow
    location: Figure 4-3, p. 53
    content: plot
    conditions: {sweep_le_deg: "0", turbulence_intensity_pct: "1.2"}
    panels:
      - {quantity: drag_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Drag (N)", range: ["0", "2.5"]}}}
      - {quantity: sideforce_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Sideforce (N)", range: ["-0.5", "1.5"]}}}
      - {quantity: lift_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Lift (N)", range: ["-5", "10"]}}}
      - {quantity: mx_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Mx (Nm)", range: ["-0.1", "0.3"]}}}
      - {quantity: my_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "My (Nm)", range: ["-0.4", "0.6"]}}}
      - {quantity: mz_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Mz (Nm)", range: ["-0.35", "0"]}}}
    notes: Six 3-D surface plots; ranges are the extreme tick labels legible in the OCR.

  - id: fig_4_4
    kind: figure
    title: Unswept wing model in turbulent flow
    location: Figure 4-4, p. 53
    content: plot
    conditions: {sweep_le_deg: "0", turbulence_intensity_pct: "7.4"}
    panels:
      - {quantity: drag_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Drag (N)", range: ["0", "3.5"]}}}
      - {quantity: sideforce_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Sideforce (N)", range: ["-0.5", "2"]}}}
      - {quantity: lift_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Lift (N)", range: ["-5", "15"]}}}
      - {quantity: mx_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Mx (Nm)", range: ["-0.1", "0.4"]}}}
      - {quantity: my_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "My (Nm)", range: ["-0.2", "0.5"]}}}
      - {quantity: mz_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Mz (Nm)", range: ["-0.4", "0.1"]}}}
    notes: >-
      Drag axis: the OCR shows ticks 0.5 ... 3.5 and a single 0 shared with the Beta axis;
      the lower limit is read as 0 (as in Figure 4-3).

  - id: fig_4_5
    kind: figure
    title: 10° Swept wing model in smooth flow
    location: Figure 4-5, p. 54
    content: plot
    conditions: {sweep_le_deg: "10", turbulence_intensity_pct: "1.2"}
    panels:
      - {quantity: drag_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Drag (N)", range: ["0", "3.5"]}}}
      - {quantity: sideforce_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Sideforce (N)", range: ["-0.5", "2"]}}}
      - {quantity: lift_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Lift (N)", range: ["-5", "15"]}}}
      - {quantity: mx_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Mx (Nm)", range: ["-0.1", "0.4"]}}}
      - {quantity: my_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "My (Nm)", range: ["-0.5", "0.5"]}}}
      - {quantity: mz_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Mz (Nm)", range: ["-0.35", "0"]}}}
    notes: Caption prints "10 Swept" (degree sign lost). Drag lower limit read as 0 (see fig_4_4).

  - id: fig_4_6
    kind: figure
    title: 10° Swept wing model in turbulent flow
    location: Figure 4-6, p. 54
    content: plot
    conditions: {sweep_le_deg: "10", turbulence_intensity_pct: "7.4"}
    panels:
      - {quantity: drag_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Drag (N)", range: ["0", "3.5"]}}}
      - {quantity: sideforce_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Sideforce (N)", range: ["-0.5", "2"]}}}
      - {quantity: lift_N, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Lift (N)", range: ["-5", "15"]}}}
      - {quantity: mx_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Mx (Nm)", range: ["-0.1", "0.4"]}}}
      - {quantity: my_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "My (Nm)", range: ["-0.2", "0.5"]}}}
      - {quantity: mz_Nm, axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Beta (deg)", range: ["-10", "0"]}, z: {label: "Mz (Nm)", range: ["-0.4", "0.1"]}}}
    notes: Caption prints "10 Swept" (degree sign lost). Drag lower limit read as 0 (see fig_4_4).

  - id: eq_4_1
    kind: values
    title: Normalized root mean square deviation
    location: Eq 4-1, p. 54
    values: {}
    notes: >-
      Formula only: NRMSD = sqrt(sum_i (theta_exp,i - theta_model,i)^2 / n) / (theta_exp,max -
      theta_exp,min).

  - id: table_4_1
    kind: table
    title: Normalized root mean square deviation for Lα
    location: Table 4-1, Sec 4.1.3, p. 55
    columns: [sweep_le_deg, turbulence_intensity_pct, nrmsd_pct_beta_0, nrmsd_pct_beta_3, nrmsd_pct_beta_6, nrmsd_pct_beta_9]
    rows:
      - ["0", "1.2", "2.99", "3.96", "4.48", "3.47"]
      - ["10", "1.2", "3.55", "12.18", "3.04", "3.78"]
      - ["0", "7.4", "3.35", "2.70", "4.32", "3.89"]
      - ["10", "7.4", "2.37", "3.07", "3.90", "2.71"]
    units: {nrmsd_pct_beta_0: "%", nrmsd_pct_beta_3: "%", nrmsd_pct_beta_6: "%", nrmsd_pct_beta_9: "%"}
    notes: >-
      Header prints "β = 0, β = 3, β = 6, β = 9" (unsigned; the test matrix is 0, -3, -6, -9) and a
      stray "α = 15" (read as the α range label). Cells print with a % sign.

  - id: table_4_2
    kind: table
    title: Normalized root mean square deviation for MYα
    location: Table 4-2, Sec 4.1.3, p. 55
    columns: [sweep_le_deg, turbulence_intensity_pct, nrmsd_pct_beta_0, nrmsd_pct_beta_3, nrmsd_pct_beta_6, nrmsd_pct_beta_9]
    rows:
      - ["0", "1.2", "7.63", "15.80", "15.41", "17.39"]
      - ["10", "1.2", "7.99", "8.41", "5.64", "8.26"]
      - ["0", "7.4", "8.63", "7.85", "13.72", "7.68"]
      - ["10", "7.4", "15.45", "10.46", "13.41", "17.13"]
    units: {nrmsd_pct_beta_0: "%", nrmsd_pct_beta_3: "%", nrmsd_pct_beta_6: "%", nrmsd_pct_beta_9: "%"}
    notes: Header as Table 4-1 (unsigned β, stray "α = 15").

  - id: table_4_3
    kind: table
    title: Normalized root mean square deviation for Yβ
    location: Table 4-3, Sec 4.1.3, p. 55
    columns: [sweep_le_deg, turbulence_intensity_pct, nrmsd_pct_alpha_-5, nrmsd_pct_alpha_0, nrmsd_pct_alpha_5, nrmsd_pct_alpha_10, nrmsd_pct_alpha_15]
    rows:
      - ["0", "1.2", "4.97", "4.43", "4.19", "1.94", "3.23"]
      - ["10", "1.2", "2.28", "1.68", "5.10", "2.44", "3.30"]
      - ["0", "7.4", "2.43", "1.59", "1.88", "3.02", "3.38"]
      - ["10", "7.4", "3.82", "3.59", "5.17", "3.22", "3.50"]
    units: {nrmsd_pct_alpha_-5: "%", nrmsd_pct_alpha_0: "%", nrmsd_pct_alpha_5: "%", nrmsd_pct_alpha_10: "%", nrmsd_pct_alpha_15: "%"}

  - id: table_4_4
    kind: table
    title: Normalized root mean square deviation for MXβ
    location: Table 4-4, Sec 4.1.3, p. 55
    columns: [sweep_le_deg, turbulence_intensity_pct, nrmsd_pct_alpha_-5, nrmsd_pct_alpha_0, nrmsd_pct_alpha_5, nrmsd_pct_alpha_10, nrmsd_pct_alpha_15]
    rows:
      - ["0", "1.2", "3.60", "1.81", "3.07", "1.56", "5.99"]
      - ["10", "1.2", "2.70", "3.87", "4.38", "4.01", "8.96"]
      - ["0", "7.4", "2.04", "2.20", "2.85", "4.47", "4.29"]
      - ["10", "7.4", "8.39", "3.67", "7.15", "4.58", "4.56"]
    units: {nrmsd_pct_alpha_-5: "%", nrmsd_pct_alpha_0: "%", nrmsd_pct_alpha_5: "%", nrmsd_pct_alpha_10: "%", nrmsd_pct_alpha_15: "%"}

  - id: table_4_5
    kind: table
    title: Normalized root mean square deviation for MZβ
    location: Table 4-5, Sec 4.1.3, p. 56
    columns: [sweep_le_deg, turbulence_intensity_pct, nrmsd_pct_alpha_-5, nrmsd_pct_alpha_0, nrmsd_pct_alpha_5, nrmsd_pct_alpha_10, nrmsd_pct_alpha_15]
    rows:
      - ["0", "1.2", "5.11", "7.32", "4.86", "2.34", "5.51"]
      - ["10", "1.2", "3.24", "1.88", "5.76", "3.32", "5.24"]
      - ["0", "7.4", "3.26", "2.64", "0.40", "4.94", "4.71"]
      - ["10", "7.4", "3.98", "2.02", "7.36", "5.04", "4.85"]
    units: {nrmsd_pct_alpha_-5: "%", nrmsd_pct_alpha_0: "%", nrmsd_pct_alpha_5: "%", nrmsd_pct_alpha_10: "%", nrmsd_pct_alpha_15: "%"}

  - id: prose_4_nrmsd
    kind: values
    title: NRMSD claims
    location: Sec 4.1.3, p. 55
    values:
      nrmsd_majority_below_pct: {printed: "5", unit: "%", quote: "the vast majority of values are below 5%"}
    notes: Also claimed, without a number, that values under high turbulence show no significant increases.

  - id: fig_4_7
    kind: figure
    title: Lift curves at each sideslip angle
    location: Figure 4-7, p. 57
    content: plot
    conditions: {sweep_le_deg: "0", turbulence_intensity_pct: "1.2"}
    panels:
      - {quantity: "lift_N at beta 0", axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Lift (N)", range: ["-2", "10"]}}}
      - {quantity: "lift_N at beta -3", axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Lift (N)", range: ["-2", "10"]}}}
      - {quantity: "lift_N at beta -6", axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Lift (N)", range: ["-2", "10"]}}}
      - {quantity: "lift_N at beta -9", axes: {x: {label: "Alpha (deg)", range: ["-5", "15"]}, y: {label: "Lift (N)", range: ["-4", "10"]}}}
    notes: >-
      "solid line for experimental data, dashed line for linear regression, β=0 top left, β=-3 top
      right, β=-6 bottom left, β=-9 bottom right"; data of the unswept wing in smooth flow (p. 56).

  - id: table_4_6
    kind: table
    title: Finding mean slope and standard deviation
    location: Table 4-6, Sec 4.1.3, p. 58
    conditions: {sweep_le_deg: "0", turbulence_intensity_pct: "1.2"}
    columns: [beta_deg, lift_curve_slope_N_per_deg]
    rows:
      - ["0", "0.5210"]
      - ["-3", "0.5439"]
      - ["-6", "0.5111"]
      - ["-9", "0.5496"]
      - ["Mean", "0.5134"]
      - ["σ", "0.0183"]
    units: {lift_curve_slope_N_per_deg: N/deg}
    notes: >-
      Header "Lift Curve Slope (N/)" (degree sign lost). The slopes are those of Figure 4-7
      (unswept wing, smooth flow). The printed mean 0.5134 is as printed.

  - id: table_4_7
    kind: table
    title: Lα average derivatives and standard deviations (N/°)
    location: Table 4-7, Sec 4.1.3, p. 58
    columns: [sweep_le_deg, turbulence_intensity_pct, mean_N_per_deg, sd_N_per_deg]
    rows:
      - ["0", "1.2", "0.531", "0.018"]
      - ["0", "7.4", "0.722", "0.024"]
      - ["10", "1.2", "0.660", "0.055"]
      - ["10", "7.4", "0.679", "0.031"]
    units: {mean_N_per_deg: N/deg, sd_N_per_deg: N/deg}
    notes: Printed as a 2x2 grid of "mean ± sd" cells (rows 0/10 Sweep, columns 1.2%/7.4% Turbulence).

  - id: table_4_8
    kind: table
    title: MYα average derivatives and standard deviations (Nm/°)
    location: Table 4-8, Sec 4.1.3, p. 59
    columns: [sweep_le_deg, turbulence_intensity_pct, mean_Nm_per_deg, sd_Nm_per_deg]
    rows:
      - ["0", "1.2", "-0.0247", "0.0025"]
      - ["0", "7.4", "-0.0191", "0.0036"]
      - ["10", "1.2", "-0.0402", "0.0022"]
      - ["10", "7.4", "-0.0200", "0.0057"]
    units: {mean_Nm_per_deg: Nm/deg, sd_Nm_per_deg: Nm/deg}
    notes: Printed as a 2x2 grid of "mean ± sd" cells.

  - id: table_4_9
    kind: table
    title: Yβ average derivatives and standard deviations (N/°)
    location: Table 4-9, Sec 4.1.3, p. 60
    columns: [sweep_le_deg, turbulence_intensity_pct, mean_N_per_deg, sd_N_per_deg]
    rows:
      - ["0", "1.2", "-0.149", "0.011"]
      - ["0", "7.4", "-0.200", "0.0093"]
      - ["10", "1.2", "-0.164", "0.023"]
      - ["10", "7.4", "-0.205", "0.014"]
    units: {mean_N_per_deg: N/deg, sd_N_per_deg: N/deg}
    notes: Printed as a 2x2 grid of "mean ± sd" cells.

  - id: table_4_10
    kind: table
    title: MXβ average derivatives and standard deviations (Nm/°)
    location: Table 4-10, Sec 4.1.3, p. 60
    columns: [sweep_le_deg, turbulence_intensity_pct, mean_Nm_per_deg, sd_Nm_per_deg]
    rows:
      - ["0", "1.2", "-0.0326", "0.0036"]
      - ["0", "7.4", "-0.0432", "0.0040"]
      - ["10", "1.2", "-0.0358", "0.0049"]
      - ["10", "7.4", "-0.0442", "0.0037"]
    units: {mean_Nm_per_deg: Nm/deg, sd_Nm_per_deg: Nm/deg}
    notes: Printed as a 2x2 grid of "mean ± sd" cells.

  - id: table_4_11
    kind: table
    title: MZβ average derivatives and standard deviations (Nm/°)
    location: Table 4-11, Sec 4.1.3, p. 61
    columns: [sweep_le_deg, turbulence_intensity_pct, mean_Nm_per_deg, sd_Nm_per_deg]
    rows:
      - ["0", "1.2", "0.027", "0.0024"]
      - ["0", "7.4", "0.038", "0.0028"]
      - ["10", "1.2", "0.030", "0.0051"]
      - ["10", "7.4", "0.038", "0.0027"]
    units: {mean_Nm_per_deg: Nm/deg, sd_Nm_per_deg: Nm/deg}
    notes: Printed as a 2x2 grid of "mean ± sd" cells.

  - id: prose_4_percentages
    kind: values
    title: Percent changes of the mean static derivatives
    location: Sec 4.1.3, pp. 58-61
    values:
      lift_alpha_sweep_smooth_pct: {printed: "24", unit: "%", quote: "in the absence of turbulence, the addition of 10 wing sweep produces a 24% increase"}
      lift_alpha_sweep_turbulent_pct: {printed: "6.0", unit: "%", quote: "In the presence of turbulence, a decrease of 6.0% in the lift curve slope is observed as the wing is swept"}
      lift_alpha_turbulence_unswept_pct: {printed: "36", unit: "%", quote: "The presence of turbulence produced a 36% increase ... for an unswept wing"}
      lift_alpha_turbulence_swept_pct: {printed: "2.8", unit: "%", quote: "but produced an insignificant (2.8% and not outside the bounds of a one-sigma range) increase in lift production for a swept wing"}
      my_alpha_sweep_smooth_pct: {printed: "63", unit: "%", quote: "the addition of 10 wing sweep produces a 63% increase in the production of a negative pitch moment"}
      my_alpha_sweep_turbulent_pct: {printed: "4.7", unit: "%", quote: "In the presence of turbulence, this increase is only 4.7%"}
      my_alpha_turbulence_unswept_pct: {printed: "23", unit: "%", quote: "The presence of turbulence produces a 23% decrease in the production of a negative pitch moment ... for an unswept wing"}
      y_beta_sweep_smooth_pct: {printed: "10", unit: "%", quote: "the addition of 10 wing sweep produces a 10% increase in the production of sideforce"}
      y_beta_sweep_turbulent_pct: {printed: "2.5", unit: "%", quote: "In the presence of turbulence, this increase is only 2.5%"}
      y_beta_turbulence_unswept_pct: {printed: "34", unit: "%", quote: "The presence of turbulence produces a 34% increase in the production of sideforce ... for an unswept wing"}
      mx_beta_sweep_smooth_pct: {printed: "9.8", unit: "%", quote: "the addition of 10 wing sweep produces a 9.8% increase in the production of a negative rolling moment"}
      mx_beta_turbulence_unswept_pct: {printed: "32", unit: "%", quote: "The presence of turbulence produces a 32% increase ... on an unswept wing"}
      mx_beta_turbulence_swept_pct: {printed: "23", unit: "%", quote: "and a 23% increase on a 10 swept wing"}
      mz_beta_sweep_smooth_pct: {printed: "11", unit: "%", quote: "the addition of 10 wing sweep produces a 11% increase in the production of a yaw moment"}
      mz_beta_sweep_turbulent_pct: {printed: "0", unit: "%", quote: "In the presence of turbulence, no change is seen in MZβ as sweep changes"}
      mz_beta_turbulence_unswept_pct: {printed: "41", unit: "%", quote: "The presence of turbulence produces a 41% increase in the production of yaw moment ... for an unswept wing"}
    notes: >-
      Magnitudes as printed; the direction (increase/decrease of |mean|) is in each quote.
      mz_beta_sweep_turbulent_pct is printed as the words "no change". Sec 4.1.5 (p. 65) adds,
      without numbers, that turbulence changes every derivative by a larger percentage than sweep.

  - id: eq_4_9
    kind: values
    title: Neutral point from the static derivatives
    location: Eq 4-9, Sec 4.1.4, p. 62
    values: {}
    notes: >-
      Formula only, printed as x_np = MYα / Lα (the results of Eq 4-10/4-11 are printed positive).
      Eq 4-10…4-12 and the percent changes of Sec 4.1.3 are computed from rounded printed numbers; the
      report compares them within the range those inputs' rounding allows, under which 0.0610 (Eq 4-11),
      0.0145 and 1.5 cm (Eq 4-12), 2.8 % and 32 % (Sec 4.1.3) are not errata: 0.0402/0.660 lies anywhere
      in 0.06079…0.06103.

  - id: eq_4_10
    kind: values
    title: Neutral point of the unswept wing
    location: Eq 4-10, Sec 4.1.4, p. 63
    values:
      my_alpha_Nm_per_deg: {printed: "-0.0247", unit: Nm/deg, quote: "xnp,unswept = -0.0247/0.531"}
      lift_alpha_N_per_deg: {printed: "0.531", unit: N/deg, quote: "xnp,unswept = -0.0247/0.531"}
      x_np_unswept_m: {printed: "0.0465", unit: m, quote: "= 0.0465 m"}

  - id: eq_4_11
    kind: values
    title: Neutral point of the swept wing
    location: Eq 4-11, Sec 4.1.4, p. 63
    values:
      my_alpha_Nm_per_deg: {printed: "-0.0402", unit: Nm/deg, quote: "xnp,swept = -0.0402/0.660"}
      lift_alpha_N_per_deg: {printed: "0.660", unit: N/deg, quote: "xnp,swept = -0.0402/0.660"}
      x_np_swept_m: {printed: "0.0610", unit: m, quote: "= 0.0610 m"}

  - id: eq_4_12
    kind: values
    title: Movement of the neutral point
    location: Eq 4-12, Sec 4.1.4, p. 63
    values:
      delta_x_np_m: {printed: "0.0145", unit: m, quote: "Δxnp = xnp,swept - xnp,unswept = 0.0610 - 0.0465 = 0.0145 m"}
      delta_x_np_prose_cm: {printed: "1.5", unit: cm, quote: "the neutral point would have moved 1.5 cm"}
      x_np_upper_bound_prose_cm: {printed: "3.2", unit: cm, quote: "calculations show that the aircraft neutral point could have moved up to 3.2cm"}

  - id: eq_4_13
    kind: values
    title: Longitudinal shift of the mean aerodynamic chord
    location: Eq 4-13, Sec 4.1.4, p. 64
    values: {}
    notes: Formula only, printed as xMAC = sin(ΛLE) (b/2) (croot + 2 ctip) / (3 (croot + ctip)).

  - id: eq_4_14
    kind: values
    title: Shift of the mean aerodynamic chord of the test wing
    location: Eq 4-14, Sec 4.1.4, p. 64
    values:
      sweep_le_deg: {printed: "10", unit: deg, quote: "xMAC = sin(10) 0.8/2 (0.3 + 2*0.2)/(3(0.3 + 0.2))"}
      span_m: {printed: "0.8", unit: m, quote: "sin(10) 0.8/2"}
      root_chord_m: {printed: "0.3", unit: m, quote: "(0.3 + 2*0.2)"}
      tip_chord_m: {printed: "0.2", unit: m, quote: "(0.3 + 2*0.2)"}
      x_mac_m: {printed: "0.0324", unit: m, quote: "= 0.0324 m"}
      x_mac_prose_cm: {printed: "3.2", unit: cm, quote: "a 10 wing sweep moves the mean aerodynamic chord by 3.2 cm"}

  # ------------------------------------------------------------------------------------
  # Section 4.2: dynamic (REEF) tests
  # ------------------------------------------------------------------------------------
  - id: prose_4_dynamic_conditions
    kind: values
    title: GenMAV geometry, grids and test conditions (REEF Low Speed Wind Tunnel)
    location: Sec 4.2.1-4.2.2, pp. 65-68
    values:
      test_section_side_m: {printed: "1", unit: m, quote: "an open jet, open test section wind tunnel with a 1 m x 1 m test section"}
      span_m: {printed: "0.610", unit: m, quote: "The unswept wing has a wingspan of 0.610 m"}
      root_chord_m: {printed: "0.127", unit: m, quote: "and a root chord of 0.127 m"}
      grid_to_model_distance_m: {printed: "1.34", unit: m, quote: "at a distance of 1.34 m from the model"}
      grid_element_max_cm: {printed: "5.1", unit: cm, quote: "the maximum grid element size is chosen to be 5.1 cm"}
      grid_distance_ratio: {printed: "26", unit: "-", quote: "at least 26 times longer than the grid elements"}
      grid_1_mesh_cm: {printed: "5.1", unit: cm, quote: "Grid 1 has a mesh width of 5.1 cm"}
      grid_1_rod_diameter_cm: {printed: "0.95", unit: cm, quote: "and a rod diameter of 0.95 cm"}
      grid_2_mesh_cm: {printed: "5.1", unit: cm, quote: "Grid 2 has a mesh width of 5.1 cm"}
      grid_2_rod_diameter_cm: {printed: "1.9", unit: cm, quote: "and a rod diameter of 1.9 cm"}
      integral_length_scale_m: {printed: "0.5", unit: m, quote: "expected to be of the order of 0.5 m"}
      anisotropy_low: {printed: "0.9", unit: "-", quote: "between 0.9 and 1.1"}
      anisotropy_high: {printed: "1.1", unit: "-", quote: "between 0.9 and 1.1"}
      expected_turbulence_intensity_pct: {printed: "3.2", unit: "%", quote: "expected to be at about 3.2%"}
      airspeed_m_s: {printed: "13", unit: m/s, quote: "All tests are run at an average speed of 13 m/s"}
      factor_count: {printed: "6", unit: "-", quote: "there are 6 variables that are changed"}

  - id: prose_4_dynamic_factor_levels
    kind: table
    title: Factor levels of the dynamic tests
    location: Sec 4.2.2, p. 68
    columns: [factor, level_1, level_2, level_3]
    rows:
      - ["turbulence_intensity_pct", "0.89", "2.71", "3.85"]
      - ["sweep_le_deg", "0", "15", "30"]
      - ["dihedral_deg", "0", "5", "10"]
      - ["alpha_deg", "-10", "0", "10"]
      - ["alpha_dot_deg_s", "0", "10", "20"]
      - ["theta_dot_deg_s", "0", "-10", "-20"]
    notes: >-
      "turbulence intensity (I = urms/U, tested at 0.89%, 2.71%, and 3.85%), leading edge sweep
      angle (ΛLE, tested at 0, 15, and 30), dihedral angle (Γ, tested at 0, 5, and 10), angle of
      attack (α, tested at -10, 0, and 10), rate of change of angle of attack (α̇, tested at 0/s,
      10/s, and 20/s), and pitch rate (θ̇, tested at 0/s, -10/s, and -20/s)". Dots over α̇, θ̇
      and degree signs restored. Design: "face-centered central composite design" (p. 69).

  - id: fig_4_8
    kind: figure
    title: Turbulence generating grids
    location: Figure 4-8, p. 66
    content: photograph

  - id: table_4_12
    kind: table
    title: Experimental turbulence intensities tested
    location: Table 4-12, Sec 4.2.1, p. 67
    columns: [mesh, turbulence_intensity_pct]
    rows:
      - ["None", "0.89"]
      - ["Grid 1", "2.71"]
      - ["Grid 2", "3.85"]
    units: {turbulence_intensity_pct: "%"}

  - id: fig_4_9
    kind: figure
    title: Test setup in REEF low speed wind tunnel
    location: Figure 4-9, p. 68
    content: photograph

  - id: table_4_13
    kind: table
    title: Natural sweep model
    location: Table 4-13, Sec 4.2.3.1, p. 71
    columns: [term, term_printed, CL, CD, CM]
    rows:
      - ["1", "0th order term", "6.60e-1", "2.07e-2", "-2.23e-1"]
      - ["a", "α (°)", "7.23e-2", "4.86e-3", "-4.35e-2"]
      - ["L", "ΛLE (°)", "-4.82e-3", "2.72e-3", "-3.48e-3"]
      - ["ad", "α̇ (°/s)", "-2.04e-2", "6.93e-5", "1.24e-2"]
      - ["td", "θ̇ (°/s)", "8.06e-3", "2.53e-4", "-5.80e-3"]
      - ["I", "I", "1.45e-1", "-4.24e-4", "1.05e-2"]
      - ["a*L", "α-ΛLE crossterm", "-3.06e-4", "0.00", "0.00"]
      - ["a*ad", "α-α̇ crossterm", "-5.85e-5", "-2.24e-4", "4.42e-4"]
      - ["a*td", "α-θ̇ crossterm", "4.44e-5", "-5.07e-5", "-2.09e-4"]
      - ["ad*td", "α̇-θ̇ crossterm", "-6.65e-4", "1.62e-5", "4.57e-4"]
      - ["a^2", "α2 term", "0.00", "1.16e-3", "0.00"]
      - ["L^2", "Λ2LE term", "0.00", "-8.79e-5", "0.00"]
      - ["I^2", "I2 term", "-3.26e-2", "0.00", "0.00"]
    notes: >-
      Term keys: a = α (deg), L = ΛLE (deg), ad = α̇ (deg/s), td = θ̇ (deg/s), I = turbulence
      intensity (%). The OCR prints α̇ and θ̇ without dots ("α (/s)", "α-α crossterm", two
      "α-θ crossterm" rows); the row identities follow Eq 4-17's term order. I is in percent.

  - id: table_4_14
    kind: table
    title: Coded sweep model
    location: Table 4-14, Sec 4.2.3.1, p. 72
    columns: [term, term_printed, CL, CD, CM]
    rows:
      - ["1", "0th order term", "5.31e-1", "3.73e-2", "-1.14e-1"]
      - ["a", "α", "6.27e-1", "3.13e-2", "-3.70e-1"]
      - ["L", "ΛLE", "-7.24e-2", "1.31e-3", "-5.22e-2"]
      - ["ad", "α̇", "-1.37e-1", "-9.25e-4", "7.86e-2"]
      - ["td", "θ̇", "1.40e-2", "4.14e-3", "-1.23e-3"]
      - ["I", "I", "-1.37e-2", "-6.27e-4", "1.55e-2"]
      - ["a*L", "α-ΛLE crossterm", "-4.58e-2", "0.00", "0.00"]
      - ["a*ad", "α-α̇ crossterm", "-5.85e-3", "-2.24e-2", "4.42e-2"]
      - ["a*td", "α-θ̇ crossterm", "4.44e-2", "-5.07e-3", "-2.09e-2"]
      - ["ad*td", "α̇-θ̇ crossterm", "-6.65e-2", "1.62e-3", "4.57e-2"]
      - ["a^2", "α2 term", "0.00", "1.16e-1", "0.00"]
      - ["L^2", "Λ2LE term", "0.00", "-1.98e-2", "0.00"]
      - ["I^2", "I2 term", "-7.15e-2", "0.00", "0.00"]
    notes: Coded units (each factor scaled to -1...+1). Dots restored as in Table 4-13.

  - id: fig_4_10
    kind: figure
    title: Lift and pitch coefficient changes with turbulence intensity in sweep model
    location: Figure 4-10, Sec 4.2.3.1, p. 73
    content: plot
    conditions: {alpha_deg: "5", alpha_dot_deg_s: "0", theta_dot_deg_s: "0", sweep_le_deg: "30"}
    panels:
      - {quantity: CL, axes: {x: {label: "Turbulence Intensity", range: ["0%", "5%"]}, y: {label: "CL", range: ["0", "1.4"]}}}
      - {quantity: CM, axes: {x: {label: "Turbulence Intensity", range: ["0%", "5%"]}, y: {label: "CM", range: ["-0.45", "0"]}}}
    notes: >-
      Conditions from the text (p. 72): "(α = 5, α̇ = 0/s, θ̇ = 0/s, ΛLE = 30)". Prose: "the lift is
      noticeably quadratic with the maximum lift occurring for turbulence between 2% and 3%".

  - id: table_4_15
    kind: table
    title: Natural dihedral model
    location: Table 4-15, Sec 4.2.3.2, p. 74
    columns: [term, term_printed, CL, CD, CM]
    rows:
      - ["1", "0th order term", "4.64e-1", "5.55e-3", "-2.45e-1"]
      - ["a", "α (°)", "7.14e-2", "5.72e-3", "-3.91e-2"]
      - ["G", "Γ (°)", "2.56e-3", "9.16e-3", "6.43e-4"]
      - ["ad", "α̇ (°/s)", "-2.04e-2", "2.71e-4", "1.06e-2"]
      - ["td", "θ̇ (°/s)", "7.06e-3", "1.35e-4", "-1.51e-2"]
      - ["I", "I", "3.91e-1", "-1.83e-4", "1.81e-2"]
      - ["a*ad", "α-α̇ crossterm", "1.05e-4", "-2.16e-4", "4.83e-4"]
      - ["a*td", "α-θ̇ crossterm", "5.37e-4", "-5.14e-5", "-2.37e-4"]
      - ["ad*td", "α̇-θ̇ crossterm", "-6.11e-4", "2.85e-5", "4.90e-4"]
      - ["td*I", "θ̇-I crossterm", "0.00", "0.00", "2.83e-3"]
      - ["a^2", "α2 term", "0.00", "1.31e-3", "0.00"]
      - ["G^2", "Γ2 term", "0.00", "-7.82e-4", "0.00"]
      - ["I^2", "I2 term", "-8.25e-2", "0.00", "0.00"]
    notes: Term keys as Table 4-13 with G = Γ (deg). The OCR prints the θ̇-I row as "θ-I crossterm".

  - id: table_4_16
    kind: table
    title: Coded dihedral model
    location: Table 4-16, Sec 4.2.3.2, p. 74
    columns: [term, term_printed, CL, CD, CM]
    rows:
      - ["1", "0th order term", "7.27e-1", "2.99e-2", "-5.80e-2"]
      - ["a", "α", "6.71e-1", "4.07e-2", "-3.19e-1"]
      - ["G", "Γ", "-1.28e-2", "6.67e-3", "3.21e-3"]
      - ["ad", "α̇", "-1.42e-1", "-1.45e-4", "5.70e-2"]
      - ["td", "θ̇", "9.41e-3", "4.20e-3", "-3.46e-2"]
      - ["I", "I", "-8.12e-4", "-2.70e-4", "-1.51e-2"]
      - ["a*ad", "α-α̇ crossterm", "1.05e-2", "-2.16e-2", "4.83e-2"]
      - ["a*td", "α-θ̇ crossterm", "5.37e-2", "-5.14e-3", "-2.37e-2"]
      - ["ad*td", "α̇-θ̇ crossterm", "-6.11e-2", "2.85e-3", "4.90e-2"]
      - ["td*I", "θ̇-I crossterm", "0.00", "0.00", "4.19e-2"]
      - ["a^2", "α2 term", "0.00", "1.31e-1", "0.00"]
      - ["G^2", "Γ2 term", "0.00", "-1.96e-2", "0.00"]
      - ["I^2", "I2 term", "-1.81e-1", "0.00", "0.00"]
    notes: Coded units. Dots restored as in Table 4-15.

  - id: fig_4_11
    kind: figure
    title: Lift and pitch coefficient changes with turbulence intensity in dihedral model
    location: Figure 4-11, Sec 4.2.3.2, p. 75
    content: plot
    conditions: {alpha_deg: "5", alpha_dot_deg_s: "0", theta_dot_deg_s: "0", dihedral_deg: "5"}
    panels:
      - {quantity: CL, axes: {x: {label: "Turbulence Intensity", range: ["0%", "5%"]}, y: {label: "CL", range: ["0", "1.4"]}}}
      - {quantity: CM, axes: {x: {label: "Turbulence Intensity", range: ["0%", "5%"]}, y: {label: "CM", range: ["-0.45", "0"]}}}
    notes: >-
      Conditions from the text (p. 74): "(α = 5, α̇ = 0/s, θ̇ = 0/s, Γ = 5)". Prose: "the lift is
      strongly quadratic with the maximum lift occurring for turbulence between 2% and 3%, while
      the pitch moment is linear with the nose-down moment being reduced as the turbulence
      increases".

# Errata: where the printed value above is wrong, the correction the report compares
# against and the evidence for it (format: README.md). The entries keep the printed value.
errata:
  - id: E4.1
    entry: table_4_6
    item: "Mean: lift_curve_slope_N_per_deg"
    printed: "0.5134"
    corrected: "0.5314"
    evidence: >-
      Transposed digits. The four slopes printed in the same table (0.5210, 0.5439, 0.5111, 0.5496)
      average to 0.53140, and Table 4-7 uses 0.531 for the same configuration. The σ = 0.0183 printed
      beside it is their sample standard deviation (the population value would be 0.0159).

  - id: E4.2
    entry: table_4_13
    item: "a*td: CL"
    printed: "4.44e-5"
    corrected: "4.44e-4"
    evidence: >-
      Exponent typo in the natural sweep model. Two entries of the coded Table 4-14 depend on it: the
      coded α–θ̇ term 4.44e-2 is h_α·h_θ̇·b = 100·b, and the coded α term 0.627 = 10·(0.0723 +
      15·(−3.06e-4) + 10·(−5.85e-5) − 10·b) needs b = 4.44e-4 (b = 4.44e-5 would give 0.667). The same
      term of the dihedral model is 5.37e-4. The regression on the reconstructed data returns 4.44e-4.

  - id: E4.3
    entry: table_4_14
    item: "td: CM"
    printed: "-1.23e-3"
    corrected: "-1.23e-2"
    evidence: >-
      Exponent typo in the coded sweep model. From the natural Table 4-13, the coded θ̇ term is
      h_θ̇·(b_θ̇ + c_α̇·b_α̇θ̇) = 10·(−5.80e-3 + 10·4.57e-4) = −1.230e-2, the same mantissa. The natural
      θ̇ value is confirmed by the coded intercept (−0.114); the alternative natural value that would
      give −1.23e-3 shifts the intercept to −0.125.

  - id: E4.4
    entry: table_4_16
    item: "G: CL"
    printed: "-1.28e-2"
    corrected: "1.28e-2"
    evidence: >-
      Sign typo in the coded dihedral model: the natural Table 4-15 gives h_Γ·b_Γ = 5·2.56e-3 =
      +1.28e-2, and the coded intercept 0.727 requires the positive natural Γ term (−Γ would give
      0.701).

  - id: E4.7
    entry: prose_4_geometry
    item: "aspect_ratio"
    printed: "0.8"
    corrected: "3.2"
    evidence: >-
      0.8 m is the span: b²/S = 0.8²/0.2 = 3.2. The measured Lα = 0.531 N/deg at q·S = 8.44 N is CLα =
      3.61 /rad, close to the Helmbold estimate for AR = 3.2 (3.48 /rad), not for AR = 0.8.
