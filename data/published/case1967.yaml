# Case (1967), "A Study of the Effects of CL-Coupling on the Lateral Stability of Aircraft in
# Atmospheric Turbulence", UTIAS: printed values, for comparison only. Transcribed as printed (OCR
# seed 001), including the readings that the rebuilt data (data/case1967/aircraft.yaml) override;
# the discrepancies are recorded next to the values, with their evidence.
#
# Conventions of this file:
# - The OCR is very poor. Spaces inside numbers ("0. 130", "2. 19") and a leading "O" for "0" are
#   repaired silently; minus signs are stored as ASCII "-". Symbols garbled by the OCR ("Ct.tp",
#   "CYP", "CIl1çt") are given their rebuilt names in the quantity column; each entry's notes give
#   the repairs that decide a value.
# - A cell that is not legible is null; its OCR fragments are quoted in the notes.
# - Lists of settings in one printed cell (the program of runs) are kept as the printed text.
# - Figures: every result curve is lost; only captions, axis ticks and a few printed labels survive.
source: case1967
entries:
  - id: case1967_table_1
    kind: table
    title: Aircraft data
    location: Appendix A, Table I, pp. 28-29
    columns: [quantity, aircraft_1, aircraft_2]
    rows:
      - ["aircraft type", "Subsonic, Swept Wing", "Supersonic Delta"]
      - ["W/S", "40", "40"]
      - ["b/2 ft", "65", "37.5"]
      - ["A", "7", "1.45"]
      - ["u0 fps", "250", "250"]
      - ["C_L0", "0.5", "0.5"]
      - ["C_L_alpha per rad", "4.0", "2.6"]
      - ["mu", "8.15", "13.9"]
      - ["c ft", "20", "66"]
      - ["i_B", "2.16", "13.3"]
      - ["C_z_alpha", "-4.5", "-2.9"]
      - ["C_m_alpha", "Varied", "Varied"]
      - ["C_m_alpha_dot", "-0.086", "-0.30"]
      - ["C_m_q", "-0.47", "-0.60"]
      - ["i_A", "1.35", "2.7"]
      - ["i_C", "3.5", "13.7"]
      - ["i_E", "0", "-3.1"]
      - ["C_l_beta'", "-0.02 -0.1 C_L", "-0.34 C_L"]
      - ["C_l_r'", "-0.01 +0.23 C_L", "0.18 C_L"]
      - ["C_n_beta'", "0.04 +0.05 C_L^2", "0.06"]
      - ["C_n_p'", "-0.12 C_L", "-0.3 C_L"]
      - ["C_n_r'", "-0.1 -0.02 C_L^2", "-0.3"]
      - ["C_y_beta", "-0.15", "-0.66"]
      - ["C_y_p", "0", "-0"]
      - ["C_y_r", "0", "0"]
      - ["C_l_p", "-0.40", "-0.18"]
      - ["C_l_beta", "-0.07", "-0.17"]
      - ["C_l_alpha_beta", "-0.40", "-0.88"]
      - ["C_l_r", "0.125", "0.090"]
      - ["C_l_alpha_r", "-0.92", "0.47"]
      - ["C_n_beta", "0.0525", "0.06"]
      - ["C_n_alpha_beta", "0.200", "0"]
      - ["C_n_p", "-0.060", "-0.150"]
      - ["C_n_alpha_p", "-0.480", "-0.780"]
      - ["C_n_r", "-0.105", "-0.30"]
      - ["C_n_alpha_r", "-0.080", "0"]
      - ["t* sec", "0.262", "0.168"]
      - ["k0m (L = 500 ft)", "0.130", "0.075"]
    units: {aircraft_1: as per quantity, aircraft_2: as per quantity}
    notes: >-
      Derivatives per rad; lateral derivatives at C_L0 below the C_L-dependent ("whole", primed)
      forms; cross-coupling derivatives per rad of alpha. OCR label repairs: "CYP -0.15 -0.66" is
      C_y_beta (the next rows are C_y_p and C_y_r); "Ctf", "Ct.tp", "C~r", "CJ,oe.r", "Cn~", "C~p" are
      C_l_beta, C_l_alpha_beta, C_l_r, C_l_alpha_r, C_n_alpha_beta, C_n_alpha_p. Aircraft 2's C_n_alpha_r
      prints as "o" on p. 29. Readings the rebuilt data override, with evidence:
      (1) A1 C_l_alpha_r "-0.92": the rebuilt value is +0.92 = 0.23 x 4.0, the sign of the positive C_L
      slope of C_l_r' (as for A2, +0.18 x 2.6 = +0.47); no eigenvalue checks it, so the sign stays
      uncertain. (2) A1 C_l_r' intercept "-0.01": the C_L0 value 0.125 printed in the same table needs
      +0.01; -0.01 would give 0.105 and a spiral root -0.0017 against the printed -0.00073.
      (3) A2 C_y_p "-0": read as 0 (|C_y_p| <= 0.05 fits the roots). (4) A2 t* = 0.168 s is used by every
      Table II seconds value, but b/(2 u0) = 37.5/250 = 0.150 s.

  - id: case1967_prose_lateral_roots
    kind: values
    title: Lateral characteristic equation and roots, control fixed
    location: Appendix A, p. 29
    values:
      a1_quartic_c3: {printed: "3.35", quote: "(10k1)^4 + 3.35 (10k1)^3 + 2.84 (10k1)^2 + 7.01 (10k1) + 0.0513 = 0"}
      a1_quartic_c2: {printed: "2.84", quote: "+ 2.84 (lOk1)2"}
      a1_quartic_c1: {printed: "7.01", quote: "+ 7.01 (lOk1)"}
      a1_quartic_c0: {printed: "0.0513", quote: "+ 0.0513 = 0"}
      a1_spiral_root: {printed: "-0.00073", unit: rad/asec, quote: "(k1)1 = -0.00073"}
      a1_roll_root: {printed: "-0.315", unit: rad/asec, quote: "(k1)2 = -0. 315"}
      a1_dutch_roll_real: {printed: "-0.00815", unit: rad/asec, quote: "(k1)3, (k1)4 = -0. 00815 ~ i. 148"}
      a1_dutch_roll_imag: {printed: "0.148", unit: rad/asec, quote: "-0. 00815 ~ i. 148"}
      a2_spiral_root: {printed: "-0.011", unit: rad/asec, quote: "(k1)1 = -0. 011"}
      a2_roll_root: {printed: "-0.1025", unit: rad/asec, quote: "(k1)2 = -0. 1025"}
      a2_dutch_roll_real: {printed: "-0.0115", unit: rad/asec, quote: "(k1)3, (k1)4 = - O. 0 115 ~ i. 163"}
      a2_dutch_roll_imag: {printed: "0.163", unit: rad/asec, quote: "- O. 0 115 ~ i. 163"}
    notes: >-
      "~" is the OCR of "±". The Aircraft 2 quartic is not printed (or lost). Discrepancy: the A1 Dutch-roll
      damping -0.00815 does not follow from the printed quartic, whose roots are -0.00073, -0.3153,
      -0.00949 ± 0.1486i; Table I gives -0.00959 ± 0.1486i. No single Table I digit change fixes it;
      replacing the quartic's 2.84 by 2.74 reproduces the printed roots (-0.318, -0.00813 ± 0.148i,
      -0.00073), which points to a slip in the report's root extraction.

  - id: case1967_table_2
    kind: table
    title: Characteristics of the lateral modes
    location: Appendix A, Table II, p. 29
    columns: [mode, quantity, aircraft_1_asec, aircraft_1_s, aircraft_2_asec, aircraft_2_s]
    rows:
      - ["spiral", "t_half", "944", "246", "63", "10.6"]
      - ["roll", "t_half", "2.19", "0.57", "6.7", "1.13"]
      - ["dutch_roll", "k1_DR", "0.148", "0.565", "0.163", "0.97"]
      - ["dutch_roll", "t_half", "84.8", "22.2", "60", "10.1"]
    units: {aircraft_1_asec: "asec (k1_DR: rad/asec)", aircraft_1_s: "s (k1_DR: rad/s)", aircraft_2_asec: "asec (k1_DR: rad/asec)", aircraft_2_s: "s (k1_DR: rad/s)"}
    notes: >-
      Seconds = asec x t* (0.262 s, 0.168 s). Discrepancy: the A1 Dutch-roll half-life 84.8 asec (22.2 s)
      matches the printed root -0.00815 but not the printed quartic or Table I (72-73 asec). A2's
      seconds use t* = 0.168 s, not b/(2 u0) = 0.150 s.

  - id: case1967_table_3
    kind: table
    title: Values of C_m_alpha for the frequency ratios nu used
    location: Appendix A, Table III, p. 30
    columns: [aircraft, nu, c_m_alpha, static_margin_pct_chord]
    rows:
      - ["1", "1.73", "-0.012", "1.0"]
      - ["1", "2.0", "-0.059", "4.7"]
      - ["1", "2.76", "-0.230", "18.3"]
      - ["2", "0.74", null, "2.8"]
      - ["2", "1.0", null, "6.4"]
      - ["2", "1.5", null, "16.0"]
      - ["2", "2.0", null, "29.6"]
    units: {c_m_alpha: per rad, static_margin_pct_chord: "% c"}
    notes: >-
      The Aircraft 2 C_m_alpha column is illegible; the OCR shows only the fragments "13", "-0.1.",
      "19", "-0. ,3", "-1.", "!?". The analysis note rebuilds it from the short-period formula and the
      legible %c column as -0.13, -0.29, -0.73, -1.35 (not printed values). nu = (k1)_SP/(k1)_DR with
      (k1)_SP^2 = (C_mq C_z_alpha/(2 mu) - C_m_alpha)/i_B and (k1)_DR = 0.148, 0.163. The %c column
      equals about -C_m_alpha (b/2)/(C_L_alpha c)·100 for A2; A1's values imply a factor near 79 instead
      of 81.25.

  - id: case1967_table_4
    kind: table
    title: RMS values used for the gust inputs (sigma = 10 fps, L = 500 ft, u0 = 250 fps)
    location: Appendix C, Table IV, p. 33
    columns: [quantity, aircraft_1, aircraft_2]
    rows:
      - ["b/2 ft", "65.", "37.5"]
      - ["k0m", "0.130", "0.075"]
      - ["sqrt(k0m)", "0.361", "0.274"]
      - ["sigma_alpha_g", "0.04", "0.04"]
      - ["sigma_alpha_g_dot", "0.0634", "0.0366"]
      - ["sigma_p_g", "0.100", "0.076"]
      - ["[100 sigma_alpha_g] volts", "4.00", "4.00"]
      - ["[100 sigma_alpha_g_dot] volts", "6.34", "3.60"]
      - ["[100 sigma_p_g] volts", "10.0", "7.60"]
    units: {aircraft_1: "non-dimensional (hatted) or volts", aircraft_2: "non-dimensional (hatted) or volts"}
    notes: >-
      "3.60" is as printed; 100 x 0.0366 = 3.66. Discrepancy (p_g level): the printed sigma_p_g equals
      6.94 sqrt(k0m) sigma^, not the 6.94 k0 sigma^ that the printed filter F_y gives (0.036 and
      0.021); the printed voltages follow the printed 0.100 and 0.076. The level simulated on the
      analog computer is therefore uncertain by a factor 2.8 (A1) or 3.7 (A2). "Values corresponding to
      the other scales ... were determined automatically by the appropriate multiplier."

  - id: case1967_prose_filter_rms
    kind: values
    title: Shaping-filter calibration figures
    location: Appendix C, pp. 31-33
    values:
      alpha_g_variance_ratio: {printed: "0.98", quote: "sigma_s^2 = ... = .98 sigma^2"}
      alpha_g_dot_rms_per_k0_sigma: {printed: "12.2", quote: "= 12.2 ko sigma"}
      phi_y_at_zero_per_k0_sigma2: {printed: "1.56", quote: "Phi_y(0) = 1.56 ko sigma^2"}
      p_g_rms_per_k0_sigma: {printed: "6.94", quote: "sigma_pg = 6.94~ko(j, which was used for calibrating the Fy filter"}
      roll_filter_gain: {printed: "1.81", quote: "Fy(s) = 1.81 sigma sqrt(3 ko/(2 pi No)) ..."}
      alpha_filter_lag_over_k0: {printed: "100", quote: "100 ko/(s + 100 ko)"}
      spanwise_cutoff_over_k0: {printed: "50", quote: "When k2 = 50ko, this spectrum can be approximated reasonably well"}
      high_pass_break_over_k0: {printed: "10^-3", quote: "a high-pass filter with a break at 10-3 ko was used in series with Fy"}
    notes: >-
      The alpha_g filter is printed as sigma sqrt(3 k0/(2 pi N0)) (s + k0/sqrt3)/(s + k0)^2 x
      100k0/(s + 100k0); F_y as 1.81 sigma sqrt(3k0/(2 pi N0)) (5k0/9k0)(s + 9k0)/(s + 5k0)
      (40k0)^2/(s + 40k0)^2 (280k0/100k0)(s + 100k0)/(s + 280k0). The OCR leaves the square of the 40k0
      factor ambiguous; the RMS 6.94 needs it squared.

  - id: case1967_table_program
    kind: table
    title: Program of runs
    location: Section 4.1, p. 23
    columns: [runs, aircraft, scale_ft, nu, rho, roll_stiffness_clphi, equilibrium_sideslip_beta0]
    rows:
      - ["4", "1", "500", "1.73 2.00 2.76", "0", "0", "0"]
      - ["4", "1", "1000", "1.73 2.00 2.76", "0", "0", "0"]
      - ["4", "1", "2000", "1.73 2.00 2.76", "0", "0", "0"]
      - ["2", "1", "500", "2.76", "0", "-0.05", "0"]
      - ["5", "2", "500", ".74 1.0 1.5 2.0", "0", "0", "0"]
      - ["5", "2", "1000", ".74 1.0 1.5 2.0", "0", "0", "0"]
      - ["5", "2", "2000", ".74 1.0 1.5 2.0", "0", "0", "0"]
      - ["2*", "2", "500", "2.0", "0", "0", "0"]
      - ["2", "2", "500", "2.0", "0", "-0.05", "0"]
      - ["2", "2", "500", "2.0", "0", "0", "0.1"]
      - ["10", "2", "500", "2.0", "0, 0.25, 0.5, 0.75, 1.0", "0", "0"]
    notes: >-
      "* Extra-length runs" ("over one hour real time", A2, L = 500 ft, nu = 2.0). The column header is
      garbled; the order (nu | rho | C_l_phi | beta0) is inferred from the rows. The unit of beta0 = 0.1
      is not legible (rad assumed). Discrepancy: for Aircraft 1's roll-stiffness runs the table prints
      nu = 2.76 but the text says "for each aircraft for the L = 500 ft., nu = 2.0 case".

  - id: case1967_prose_findings
    kind: values
    title: Surviving numbers of the results and conclusions
    location: Sections 4.1-4.3 and V, pp. 22-26
    values:
      airspeed_fps: {printed: "250", unit: fps, quote: "The aircraft speed uo was kept constant at 250 fps."}
      gust_intensity_fps: {printed: "10", unit: fps, quote: "the gust intensity sigma was taken as 10 fps., which corresponds to very rough turbulence"}
      run_length: {printed: "six", unit: min, quote: "Each run corresponded to about six minutes real time"}
      averaging_time_s: {printed: "100", unit: s, quote: "The averaging time constant T was chosen equal to 100 seconds, which was about one quarter the length of an average run"}
      extra_length_run: {printed: "one", unit: h, quote: "an extremely long run (over one hour real time) was made"}
      rms_increase_order_pct: {printed: "10", unit: "%", quote: "Increases in the RMS value of the lateral response resulting from the CL-coupling are of the order of 10 percent"}
      rms_increase_max_pct: {printed: null, unit: "%", quote: "increases in the RMS response; which are as high as 1 ~ percent"}
      peak_increase_pct: {printed: "50", unit: "%", quote: "the oscillatory peaks of the response can be up to 50 percent greater than the corresponding peaks for the uncoupled case"}
      roll_stiffness_per_rad: {printed: "-0.05", unit: per rad, quote: "using the value C_l_phi = -0.05 per radian"}
      correlation_flattening_first: {printed: "0.5", quote: "There is a general flattening beginning at rho = 0.5 for ..."}
      correlation_flattening_second: {printed: "0.75", quote: "and at 0.75 for both ... The slight tendency to peak at 0.75 ... is not believed to be significant"}
    notes: >-
      The second digit of "as high as 1~ percent" is lost (10-19 %). The variables named in the
      correlation and nu remarks are garbled (beta, phi or r). These values were measured on single
      coupled/uncoupled pairs of about 400 s. Qualitative findings: no lateral instability under any
      condition; Aircraft 2 more sensitive than Aircraft 1; eta generally increases with nu and
      decreases with increasing scale; roll stiffness "almost eliminated" the effect; beta0 gave the
      highest eta obtained; eta rises slowly with rho; RMS alpha increases with nu and is relatively
      independent of scale.

  - id: case1967_fig_1
    kind: figure
    title: "Spectrum function - vertical and side velocity components"
    location: Fig 1, p. 36
    content: plot
    axes: {x: {label: "REDUCED FREQUENCY - k1", range: ["k0/10", "100 k0"]}, y: {label: "spectrum", range: [null, null]}}
    notes: >-
      Legible labels: "k2 = 50 k0", "k2 = oo" (infinity), "SIMULATED SPECTRUM". Curves lost.

  - id: case1967_fig_2
    kind: figure
    title: "Spectrum function - spanwise gradient of vertical velocity"
    location: Fig 2, p. 37
    content: plot
    axes: {x: {label: "REDUCED FREQUENCY k1", range: [null, "1000 k0"]}, y: {label: "spectrum", range: [null, null]}}
    notes: Legible label "SIMULATED SPECTRUM". Curves lost.

  - id: case1967_fig_4
    kind: figure
    title: Recorded time histories of a typical run
    location: Fig 4, p. 39
    content: plot
    notes: Caption fragment "= 1.0, COUPLED)". Traces lost.

  - id: case1967_fig_5
    kind: figure
    title: Comparison of coupled and uncoupled roll rate response
    location: Fig 5, p. 40
    content: plot
    notes: >-
      Caption fragment "L = 500 FT., nu = 2.0". The text calls it the pitch-rate response; the caption
      says roll rate (more likely right). A section of the extra-length run; a "100 sec." time mark.

  - id: case1967_fig_8
    kind: figure
    title: Comparison of coupled and uncoupled response (Aircraft 1, L = 1000 ft)
    location: Fig 8, p. 43
    content: plot
    axes: {x: {label: "nu", range: [null, null]}, y: {label: "eta", range: ["1.0", "1.2"]}}
    notes: Printed uncoupled RMS fragment "=6·1" (variable and unit lost); axis ticks 1·0 and 1·2.

  - id: case1967_fig_9
    kind: figure
    title: Comparison of coupled and uncoupled response for Aircraft 1 with L = 2000 ft
    location: Fig 9, p. 44
    content: plot
    notes: Printed uncoupled RMS fragment "3·5 °/sec" (a rate, probably r); the rest lost.

  - id: case1967_fig_11
    kind: figure
    title: Comparison of coupled and uncoupled response for Aircraft 2 with L = 1000 ft
    location: Fig 11, p. 46
    content: plot
    axes: {x: {label: "nu", range: [null, null]}, y: {label: "eta", range: [null, "1.2"]}}
    notes: Axis tick "1·2"; the text puts the C_l_phi and beta0 symbols in "Figure 11", but those runs are at L = 500 ft (Fig 10).
  # Figures the OCR keeps no numbers of (captions from the text and the legible fragments).
  - id: case1967_fig_3
    kind: figure
    title: Arrangement for study of coupling phenomenon
    location: Fig 3, p. 38
    content: diagram
    notes: 'Block diagram (caption "FIG: 3 ARRANGEMENT FOR STUDY OF COUPLING PHENOMENON"): gust inputs, longitudinal and lateral equations, coupled/uncoupled switch, mean square circuits.'
  - id: case1967_fig_6
    kind: figure
    title: Typical time histories of the mean and variance
    location: Fig 6, Sec 4.2
    content: plot
    notes: 'Text: "Typical time histories of the mean and variance are shown in Figure 6." The traces are lost.'
  - id: case1967_fig_7
    kind: figure
    title: Comparison of coupled and uncoupled response for Aircraft 1 with L = 500 ft
    location: Fig 7, p. 42
    content: plot
    notes: 'Caption "FIG: 7 COMPARISON OF COUPLED AND UNCOUPLED RESPONSE FOR" (rest lost); the aircraft and scale follow the program of runs (Figs 7-9 Aircraft 1, L = 500, 1000, 2000 ft). The text cites it for the roll-stiffness point ("see Figures 7 and 10").'
  - id: case1967_fig_10
    kind: figure
    title: Comparison of coupled and uncoupled response for Aircraft 2 with L = 500 ft
    location: Fig 10, p. 45
    content: plot
    notes: 'Caption "FIG: 10 COMPARISON OF COUPLED AND UNCOUPLED RESPONSE FOR" (rest lost); Aircraft 2, L = 500 ft by the program of runs; carries the roll-stiffness and beta0 points.'
  - id: case1967_fig_12
    kind: figure
    title: Comparison of coupled and uncoupled response for Aircraft 2 with L = 2000 ft
    location: Fig 12
    content: plot
    notes: 'Caption lost; Aircraft 2, L = 2000 ft by the program of runs.'
  - id: case1967_fig_13
    kind: figure
    title: RMS angle of attack against the frequency ratio, with L as a parameter
    location: Fig 13, Sec 4.2
    content: plot
    notes: 'Text: "a plot of the RMS angle of attack response against nu, with L as a parameter, is shown in Figure 13 for Aircraft 1 and 2". Curves lost.'
  - id: case1967_fig_14
    kind: figure
    title: Effect of correlated side and vertical gust components
    location: Fig 14, Sec 4.2
    content: plot
    notes: 'Text: "the ordinates have been normalized by dividing through by the values of eta" at zero correlation; "a rather slow rise in eta with rho". Curves lost.'
  - id: case1967_fig_15
    kind: figure
    title: Analog computer diagram (equations of motion, part 1)
    location: Fig 15, Appendix B
    content: diagram
  - id: case1967_fig_16
    kind: figure
    title: Analog computer diagram (equations of motion, part 2)
    location: Fig 16, Appendix B
    content: diagram
  - id: case1967_fig_17
    kind: figure
    title: Generation of the gust input signals and the correlation circuit
    location: Fig 17, Appendix C
    content: diagram
  - id: case1967_fig_18
    kind: figure
    title: Analog diagram of the alpha_g / beta_g shaping filter
    location: Fig 18, Appendix C
    content: diagram
  - id: case1967_fig_19
    kind: figure
    title: Analog diagram of the p_g shaping filter
    location: Fig 19, Appendix C
    content: diagram
  - id: case1967_fig_20
    kind: figure
    title: Averaging circuits (running mean and variance)
    location: Fig 20, Appendix D
    content: diagram

# Errata: where the printed value above is wrong, the correction the report compares
# against and the evidence for it (format: README.md). The entries keep the printed value.
errata:
  - id: EC.1
    entry: case1967_prose_lateral_roots
    item: "a1_dutch_roll_real"
    printed: "-0.00815"
    corrected: "-0.0095"
    evidence: >-
      The report's own printed quartic (10k1)⁴ + 3.35(10k1)³ + 2.84(10k1)² + 7.01(10k1) + 0.0513 = 0 has
      the roots −0.00073, −0.3153 and −0.00949 ± 0.1486i, not −0.00815 ± 0.148i; Table I gives −0.00959
      ± 0.1486i. No single Table I digit change gives −0.00815. Replacing the quartic's 2.84 by 2.74
      reproduces the printed Dutch-roll and spiral roots (−0.00813 ± 0.148i, −0.00073) but not the
      roll root (−0.318 against the printed −0.315, which the quartic as printed gives: −0.3153), so
      no single change of the quartic gives every printed root: a slip in extracting the Dutch-roll
      pair, not in the data.

  - id: EC.1a
    entry: case1967_table_2
    item: "dutch_roll, t_half: aircraft_1_asec"
    printed: "84.8"
    corrected: "73.0"
    evidence: >-
      Follows the printed root −0.00815 (ln 2/0.00815 = 85.0 asec) that the printed quartic contradicts
      (EC.1); the quartic's −0.00949 gives ln 2/0.00949 = 73.0 asec.

  - id: EC.1b
    entry: case1967_table_2
    item: "dutch_roll, t_half: aircraft_1_s"
    printed: "22.2"
    corrected: "19.1"
    evidence: >-
      EC.1a in seconds: 73.0 asec × t* (0.262 s) = 19.1 s.

  - id: EC.2
    entry: case1967_table_4
    item: "sigma_p_g: aircraft_1"
    printed: "0.100"
    corrected: "0.036"
    evidence: >-
      The printed filter F_y, calibrated (Appendix C) to σ_pg = 6.94 k0σ̂, gives 6.94 × 0.130 × 0.04 =
      0.0361; the printed 0.100 is 6.94 × √k0m × σ̂ = 6.94 × 0.361 × 0.04, with √k0m printed in the same
      table. Which level the analog computer ran is not recoverable (factor 2.8), so case1967_runs
      simulates both (`pg_levels`).

  - id: EC.2a
    entry: case1967_table_4
    item: "sigma_p_g: aircraft_2"
    printed: "0.076"
    corrected: "0.0208"
    evidence: >-
      As EC.2: 6.94 × 0.075 × 0.04 = 0.0208 from the filter; the printed 0.076 is 6.94 × 0.274 × 0.04
      (factor 3.7).

  - id: EC.2b
    entry: case1967_table_4
    item: "[100 sigma_p_g] volts: aircraft_1"
    printed: "10.0"
    corrected: "3.61"
    evidence: >-
      The voltage is 100 × σ_pg, so it inherits EC.2: 100 × 0.0361 = 3.61 V.

  - id: EC.2c
    entry: case1967_table_4
    item: "[100 sigma_p_g] volts: aircraft_2"
    printed: "7.60"
    corrected: "2.08"
    evidence: >-
      The voltage is 100 × σ_pg, so it inherits EC.2a: 100 × 0.0208 = 2.08 V.

  - id: EC.3
    entry: case1967_table_4
    item: "[100 sigma_alpha_g_dot] volts: aircraft_2"
    printed: "3.60"
    corrected: "3.66"
    evidence: >-
      The voltage is 100 × σ_α̇g, and the same column prints σ_α̇g = 0.0366 (= 12.2 × 0.075 × 0.04).
