# Roberts (2012), Chapter 6 "Aircraft Model Parametric in Turbulence" (pp. 98-133): published items for
# comparison only. Transcribed as printed (OCR seed), typos included; errata are argued elsewhere.
#
# Conventions of this file:
# - Minus signs: the OCR prints U+2212 ("−"); stored as ASCII "-" so that every numeric cell parses.
# - Degree signs: the OCR renders the superscript degree sign as a trailing "o" ("186.6o"); dropped,
#   the unit is given in `units`.
# - Figures: `range` is [first, last] tick label legible in the OCR (Matlab-style axes, whose end ticks
#   are the limits). Multi-panel figures list `panels` (name, axes, legend) in OCR order instead of a
#   single `axes`. Legends given only by line styles in a caption are listed as the caption prints them.
#   OCR joins words at line breaks in captions and splits axis labels; both are repaired silently
#   unless a note says otherwise.
# - Dots over symbols are lost in the OCR: the left-hand sides of Eq 6-35/6-36/6-38/6-40 print
#   "u w q θ" for the derivatives u̇ ẇ q̇ θ̇, and the intensity in Eq 6-39/6-40 prints "I" for the
#   perturbation Ĩ = I - 3.5 (Eq 6-39 reads "I = 3.5 + I" in the OCR).
# - Matrix cells "0" that stand for an absent term (the I and I² coefficients of the q and θ columns,
#   the kinematic θ row) are structural, exact zeros, not rounded values: compare them exactly.
# - Turbulence intensity I is in percent throughout the chapter.
source: roberts2012
entries:
  # ------------------------------------------------------------------ equations
  - id: eq_6_35
    kind: values
    title: Structure of the AVL longitudinal model (numbers printed in the symbolic matrices)
    location: Eq 6-35, Sec. 6.2, p. 107
    values:
      A_1_4:
        printed: "-9.81"
        unit: m/s^2
        quote: "A(1, 1) A(1, 2) A(1, 3) −9.81"
      A_2_4: {printed: "0", quote: "A(2, 1) A(2, 2) A(2, 3) 0"}
      A_3_4: {printed: "0", quote: "A(3, 1) A(3, 2) A(3, 3) 0"}
      A_4_1: {printed: "0", quote: "0 0 1 0"}
      A_4_2: {printed: "0", quote: "0 0 1 0"}
      A_4_3: {printed: "1", quote: "0 0 1 0"}
      A_4_4: {printed: "0", quote: "0 0 1 0"}
      B_4_1: {printed: "0", quote: "B(1, 1) / B(2, 1) / B(3, 1) / 0 (input column, one entry per line)"}
    notes: >-
      States [u, w, q, θ], input δe. All other entries are printed as symbols A(i, j) and B(i, 1).
      The zeros and the 1 are exact (kinematics θ̇ = q and θ0 = 0); -9.81 is -g, unit inferred.

  - id: eq_6_36
    kind: matrices
    title: Longitudinal model of the GenMAV from AVL
    location: Eq 6-36, Sec. 6.2, p. 107
    states: [u, w, q, theta]
    inputs: [delta_e]
    matrices:
      A:
        - ["-0.0232", "0.9007", "-2.515", "-9.81"]
        - ["-1.0483", "-2.9010", "12.31", "0"]
        - ["0.7266", "-17.93", "-6.222", "0"]
        - ["0", "0", "1", "0"]
      B:
        - ["-0.0105"]
        - ["0.1302"]
        - ["3.798"]
        - ["0"]
    units: {u: m/s, w: m/s, q: rad/s, theta: rad, delta_e: rad}
    notes: >-
      As printed. Units are not printed with the equation; they are inferred from the -9.81 gravity
      entry and from Eq 6-41 (q in rad/s, θ in rad); the unit of δe is not stated anywhere. The
      same numbers reappear as the longitudinal block of Eq 8-1 (p. 154), identical digit for digit.
      Row 4 is the kinematic θ̇ = q (exact). Left-hand side printed "u w q θ" (dots lost).

  - id: eq_6_38
    kind: matrices
    title: Longitudinal GenMAV model parameterized (quadratically) in turbulence intensity
    location: Eq 6-38, Sec. 6.2, p. 109
    states: [u, w, q, theta]
    inputs: [delta_e]
    matrices:
      A0:
        - ["-0.0232", "0.901", "-2.52", "-9.81"]
        - ["-1.05", "-2.90", "12.3", "0"]
        - ["0.727", "-17.9", "-6.22", "0"]
        - ["0", "0", "1", "0"]
      A1:
        - ["-0.00608", "0.193", "0", "0"]
        - ["-0.2249", "-0.444", "0", "0"]
        - ["-0.0357", "0.568", "0", "0"]
        - ["0", "0", "0", "0"]
      A2:
        - ["0.00135", "-0.0434", "0", "0"]
        - ["0.0506", "0.0985", "0", "0"]
        - ["0.000345", "-0.00270", "0", "0"]
        - ["0", "0", "0", "0"]
      B:
        - ["-0.0105"]
        - ["0.1302"]
        - ["3.7980"]
        - ["0"]
    units: {u: m/s, w: m/s, q: rad/s, theta: rad, delta_e: rad, I: "%"}
    notes: >-
      A(I) = A0 + A1·I + A2·I², I = turbulence intensity in percent. Printed entry by entry as
      polynomials, e.g. A(1,1) = "−0.0232 − 0.00608I + 0.00135I 2" (the OCR prints I² as "I 2");
      the A1/A2 split is a reading of those polynomials, signs carried into the coefficients. Only
      the u and w columns of rows 1-3 carry I terms; every "0" in A1 and A2 is an absent term
      (exact). The q column prints -2.52, 12.3, -6.22 (AVL values rounded to 3 s.f.) and B(3,1) prints
      "3.7980" (four decimals, unlike the 3.798 of Eq 6-36). Left-hand side printed "u w q θ".

  - id: eq_6_39
    kind: values
    title: Turbulence intensity as a perturbation about the linearisation point
    location: Eq 6-39, Sec. 6.4.1, p. 114
    values:
      nominal_intensity_pct:
        printed: "3.5"
        unit: "%"
        quote: "I = 3.5 + I (6–39)"
    notes: >-
      Printed (OCR) "I = 3.5 + I": the tilde over the second I (the perturbation Ĩ) is lost. Read as
      I = 3.5 + Ĩ.

  - id: eq_6_40
    kind: matrices
    title: Longitudinal GenMAV model linearised with respect to turbulence intensity about 3.5 %
    location: Eq 6-40, Sec. 6.4.1, p. 114
    states: [u, w, q, theta]
    inputs: [delta_e]
    matrices:
      A0:
        - ["-0.02798", "1.045", "-2.515", "-9.81"]
        - ["-1.216", "-3.250", "12.31", "0"]
        - ["0.6060", "-15.97", "-6.222", "0"]
        - ["0", "0", "1", "0"]
      A1:
        - ["0.003352", "-0.1107", "0", "0"]
        - ["0.1292", "0.2448", "0", "0"]
        - ["-0.03324", "0.5494", "0", "0"]
        - ["0", "0", "0", "0"]
      B:
        - ["-0.0105"]
        - ["0.1302"]
        - ["13.7980"]
        - ["0"]
    units: {u: m/s, w: m/s, q: rad/s, theta: rad, delta_e: rad, I: "%"}
    notes: >-
      A(Ĩ) = A0 + A1·Ĩ with Ĩ = I - 3.5 (percent); the OCR prints Ĩ as "I". Printed entry by entry,
      e.g. "−0.02798 + 0.003352I", "1.045− 0.1107I". B(3,1) is printed "13.7980" (as printed; Eq 6-36
      prints 3.798 and Eq 6-38 prints 3.7980 for the same entry). The q and θ columns are the AVL
      values of Eq 6-36 at full printed precision (-2.515, 12.31, -6.222), not the rounded Eq 6-38
      ones. Every "0" in A1 is an absent term (exact). The same A0/A1 reappear as the longitudinal
      block of Eq 8-2 (p. 156), identical digit for digit; Eq 8-2 prints B(3,1) as 3.798.

  - id: eq_6_41
    kind: matrices
    title: Initial condition of the example simulation of the expanded (fifth-order PC) system
    location: Eq 6-41, Sec. 6.5.6, p. 128
    states: [u_0, u_1, u_2, u_3, u_4, u_5, w_0, w_1, w_2, w_3, w_4, w_5,
             q_0, q_1, q_2, q_3, q_4, q_5, theta_0, theta_1, theta_2, theta_3, theta_4, theta_5]
    inputs: []
    matrices:
      x0:
        - ["2"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["1"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["-0.2"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0.1"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0"]
        - ["0"]
    units: {u: m/s, w: m/s, q: rad/s, theta: rad}
    notes: >-
      Printed as "u0 = 2 m/s; u1, ... , u5 = 0 m/s; w0 = 1 m/s; w1, ... ,w5 = 0 m/s; q0 = −0.2 rad/s;
      q1, ... , q5 = 0 rad/s; θ0 = 0.1 rad; θ1, ... , θ5 = 0 rad". Subscripts are PC orders; the
      column is written in the expanded system's state order (state-major, so θ0 is the 19th state,
      as stated in Sec. 6.5.5). The higher-order zeros are exact ("no uncertainty" in the initial
      state). The text before Fig 6-18 cites "Figure ??" (broken reference, as printed).

  # ------------------------------------------------------------------ tables
  - id: table_6_1
    kind: table
    title: Magnitudes of state fluctuations relative to θ for short period modes
    location: Table 6-1, Sec. 6.5.3, p. 121
    columns: [state, parameterized_short_period, expanded_mode_1, expanded_mode_2, expanded_mode_3,
              expanded_mode_4, expanded_mode_5, expanded_mode_6]
    rows:
      - ["u", "2.427", "2.408", "2.394", "2.375", "2.385", "2.375", "2.376"]
      - ["alpha", "0.9891", "0.9864", "0.9837", "0.9755", "0.9814", "0.9788", "0.9771"]
      - ["q", "14.71", "14.33", "13.95", "12.86", "13.66", "13.37", "13.08"]
    notes: >-
      Printed headers: "Parameterized System / Short Period Mode" and "Expanded System / Mode 1 ...
      Mode 6". The expanded-system columns are the 0th-order states (u0, w0 shown as α, q0) relative
      to θ0. Ratios |x|/|θ|; units are not printed (u in (m/s)/rad, α and q in rad/rad and
      (rad/s)/rad if the Eq 6-40 units are used; α is w/U0). State labels printed "u", "α", "q".
      The OCR runs the header and all three rows into one line; split at the state labels.

  - id: table_6_2
    kind: table
    title: Phase lead of states relative to θ for short period modes
    location: Table 6-2, Sec. 6.5.3, p. 121
    columns: [state, parameterized_short_period_deg, expanded_mode_1_deg, expanded_mode_2_deg,
              expanded_mode_3_deg, expanded_mode_4_deg, expanded_mode_5_deg, expanded_mode_6_deg]
    rows:
      - ["u", "186.6", "183.6", "180.4", "170.9", "178.0", "175.4", "172.9"]
      - ["alpha", "11.79", "10.90", "10.00", "7.298", "9.296", "8.580", "7.857"]
      - ["q", "108.3", "108.2", "108.1", "107.8", "108.0", "108.0", "107.9"]
    units: {parameterized_short_period_deg: deg, expanded_mode_1_deg: deg, expanded_mode_2_deg: deg,
            expanded_mode_3_deg: deg, expanded_mode_4_deg: deg, expanded_mode_5_deg: deg,
            expanded_mode_6_deg: deg}
    notes: >-
      Degree signs printed as a trailing "o" in the OCR ("186.6o"), dropped. Headers as Table 6-1
      (Modes 1-6). Phase lead of u0, α0, q0 relative to θ0.

  - id: table_6_3
    kind: table
    title: Magnitudes of state fluctuations relative to θ for phugoid modes
    location: Table 6-3, Sec. 6.5.3, p. 122
    columns: [state, parameterized_phugoid, expanded_mode_7, expanded_mode_8, expanded_mode_9,
              expanded_mode_10, expanded_mode_11, expanded_mode_12]
    rows:
      - ["u", "9.921", "10.63", "15.82", "11.46", "14.24", "12.16", "13.00"]
      - ["alpha", "0.0042", "0.0044", "0.0164", "0.0055", "0.0122", "0.0070", "0.0090"]
      - ["q", "0.9846", "0.9195", "0.6187", "0.8532", "0.6872", "0.8041", "0.7524"]
    notes: >-
      Printed headers: "Parameterized System / Phugoid Mode" and "Expanded System / Mode 7 ... Mode
      12". Same ratio convention as Table 6-1. The OCR runs the header and rows into one line; split
      at the state labels.

  - id: table_6_4
    kind: table
    title: Phase lead of states relative to θ for phugoid modes
    location: Table 6-4, Sec. 6.5.3, p. 122
    columns: [state, parameterized_phugoid_deg, expanded_mode_7_deg, expanded_mode_8_deg,
              expanded_mode_9_deg, expanded_mode_10_deg, expanded_mode_11_deg, expanded_mode_12_deg]
    rows:
      - ["u", "98.49", "97.74", "94.39", "96.96", "95.09", "96.41", "95.85"]
      - ["alpha", "8.655", "33.34", "85.51", "55.63", "81.43", "67.12", "75.22"]
      - ["q", "97.68", "97.18", "95.00", "96.71", "95.53", "96.34", "95.95"]
    units: {parameterized_phugoid_deg: deg, expanded_mode_7_deg: deg, expanded_mode_8_deg: deg,
            expanded_mode_9_deg: deg, expanded_mode_10_deg: deg, expanded_mode_11_deg: deg,
            expanded_mode_12_deg: deg}
    notes: >-
      Degree signs printed as a trailing "o", dropped. The table header lists Modes 7-12; the
      sentence introducing it says "Modes 1-6 of the expanded system in Table 6-4" (as printed, a
      slip in the text, not in the table).

  - id: table_6_5
    kind: table
    title: Phase lag of states of expanded system
    location: Table 6-5, Sec. 6.5.5, p. 127
    columns: [state, mode_10_deg, mode_11_deg]
    rows:
      - ["theta_0", "0", "0"]
      - ["theta_1", "-0.5", "183.6"]
      - ["theta_2", "-3.4", "180.2"]
      - ["theta_3", "180.3", "145.7"]
      - ["theta_4", "179.7", "-2.1"]
      - ["theta_5", "177.3", "181.3"]
    units: {mode_10_deg: deg, mode_11_deg: deg}
    notes: >-
      State labels printed θ0 ... θ5 (the PC coefficients of θ, expanded states 19-24). The θ0 row is
      printed "0 0" without degree signs (reference phase, exact); the other cells carry a trailing
      "o" (degree sign), dropped. The minus signs in this table are ASCII hyphens in the OCR
      ("-0.5o"). Titled "Phase lag", whereas Tables 6-2/6-4 are "Phase lead" (as printed).

  # ------------------------------------------------------------------ prose values
  - id: prose_6_parametric_sweep
    kind: values
    title: Intensity ranges of the parametric analysis and of the wind tunnel data
    location: Sec. 6.3.1, pp. 109-110; Sec. 6.4.2, p. 115
    values:
      sweep_min_pct:
        printed: "0"
        unit: "%"
        quote: "The eigenvalues of the parametric system are plotted in Figure 6-1 as turbulence intensity varies from 0% to 10%."
      sweep_max_pct:
        printed: "10"
        unit: "%"
        quote: "as turbulence intensity varies from 0% to 10%"
      tested_max_pct:
        printed: "4"
        unit: "%"
        quote: "the wind tunnel testing upon which this model is based only tested turbulence intensities up to 4%"
    notes: The same 0 % to 10 % sweep is stated for the linearised system (Fig 6-6, p. 115).

  - id: prose_6_phugoid_split
    kind: values
    title: Turbulence intensity at which the phugoid of Eq 6-38 splits into two real modes
    location: Sec. 6.3.1, p. 110
    values:
      phugoid_split_intensity_pct:
        printed: "7.4"
        unit: "%"
        quote: "Figure 6-1 even shows that with high enough turbulence intensity (7.4% according to this model), the oscillatory phugoid mode would break down into one convergent mode and one divergent mode."
    notes: >-
      "this model" is the quadratic Eq 6-38. The text adds that for small turbulence the phugoid
      damping ratio and frequency increase, then both decrease until the split (Fig 6-2).

  - id: prose_6_mode_shape_phases
    kind: values
    title: Phase statements about the parameterized mode shapes (Figs 6-3, 6-4)
    location: Sec. 6.3.2, pp. 110-112
    values:
      short_period_q_lead_deg:
        printed: "90"
        unit: deg
        quote: "The pitch rate dominates while leading the pitch angle oscillations by just over 90o."
      short_period_u_phase_deg:
        printed: "180"
        unit: deg
        quote: "the longitudinal velocity component still remains closer to being 180o out of phase until the turbulence intensity gets quite large"
      phugoid_q_and_u_lead_deg:
        printed: "90"
        unit: deg
        quote: "both pitch rate and longitudinal variations lead pitch angle oscillations by about 90o while turbulence intensity variations remain small"
    notes: >-
      Qualitative bounds, not measured values: "just over 90" (a lower bound), "closer to 180",
      "about 90". Degree signs printed "o". Short period: α "varies by nearly exactly the same amount
      as the pitch angle and stays nearly in phase with the pitch angle".

  - id: prose_6_linearization
    kind: values
    title: Linearisation point, assumed spread and range of validity of Eq 6-40
    location: Sec. 6.4.1, pp. 113-114; Sec. 6.4.2-6.4.3, pp. 115-117
    values:
      linearization_intensity_pct:
        printed: "3.5"
        unit: "%"
        quote: "To linearize the model, a turbulence intensity of 3.5% is chosen to be the nominal condition about which the force and moment derivatives are linearized."
      intensity_std_dev_pct:
        printed: "1"
        unit: "%"
        quote: "when used in conjunction with a standard deviation of 1% turbulence to be used in later analysis"
      trusted_range_min_pct:
        printed: "0"
        unit: "%"
        quote: "this level of turbulence intensity lies in the middle of the range over which the linearized model can be trusted, 0-7%"
      trusted_range_max_pct:
        printed: "7"
        unit: "%"
        quote: "the linearized system is in agreement with the quadratic system on the frequency and damping ratios of the longitudinal modes until turbulence intensity exceeds 7%"
    notes: >-
      7 % is repeated for Fig 6-8 ("closest agreement for turbulence intensities of less than 7%")
      and Fig 6-9 ("within the range of 0-7% turbulence").

  - id: prose_6_pc_order
    kind: values
    title: PC expansion orders and sizes (Sec. 6.5.1, Figs 6-11 and 6-12)
    location: Sec. 6.5.1, pp. 118-119
    values:
      convergence_check_order:
        printed: "9"
        quote: "the parametric dynamics of Equation 6–40 is expanded by the process shown in Section 5.3 using Hermite polynomials up to the 9th order"
      convergence_check_states:
        printed: "40"
        quote: "As a result of this process, the PCE system has 40 states and exhibits 20 oscillatory modes."
      convergence_check_oscillatory_modes:
        printed: "20"
        quote: "exhibits 20 oscillatory modes"
      states_per_physical_state:
        printed: "10"
        quote: "Within each mode the first 10 states relate to the u state, the second group of 10 states relate to the w state, the third group of 10 states relate to the q state, and the final 10 states relate to the θ state."
      decline_after_order:
        printed: "4"
        quote: "the average relative magnitude of the modal components steadily declines with increasing order once the order passes four"
      analysis_order:
        printed: "5"
        quote: "As a result, a fifth order approximation is used for all later analysis."
    notes: >-
      Counts and orders, exact. "four" and "fifth" are printed as words. The text says the magnitude
      "is average across all 10 modes" and then "averaged across all 20 modes" (as printed; 20
      oscillatory modes is the stated count).

  - id: prose_6_mode_numbering
    kind: values
    title: Mode and state numbering of the fifth-order expanded system
    location: Sec. 6.5.2, p. 121; Sec. 6.5.4-6.5.5, pp. 123-126
    values:
      short_period_modes_first:
        printed: "1"
        quote: "The modes 1-6 are short period modes and modes 7-12 are phugoid modes."
      short_period_modes_last:
        printed: "6"
        quote: "modes 1-6 are short period modes"
      phugoid_modes_first:
        printed: "7"
        quote: "modes 7-12 are phugoid modes"
      phugoid_modes_last:
        printed: "12"
        quote: "modes 7-12 are phugoid modes"
      short_period_mode_count:
        printed: "6"
        quote: "The mean and variance bounds of all four physical states in all six short period modes of the expanded system are shown in Figure 6-15."
      phugoid_mode_count:
        printed: "6"
        quote: "Figure 6-16 shows the variation in the mean values of all four states for one of the six phugoid modes of the expanded system."
      theta0_state_index:
        printed: "19"
        quote: "the mean of the pitch angle is the 19th state of the expanded system (from hereon this state is referred to as θ0)"
      theta_higher_order_first_index:
        printed: "20"
        quote: "the variance of the pitch rate is the sum of the squares of the 20th through 24th states of the system (from hereon these states are referred to as θ1 through θ5)"
      theta_higher_order_last_index:
        printed: "24"
        quote: "the 20th through 24th states"
    notes: >-
      1-based state indices, exact. "pitch rate" in the θ1..θ5 sentence is as printed (the states are
      those of the pitch angle θ). Table 6-5 reports θ0..θ5 for Modes 10 and 11.

  - id: prose_6_table_6_5_phases
    kind: values
    title: Phase statements accompanying Table 6-5
    location: Sec. 6.5.5, pp. 126-127
    values:
      in_or_out_of_phase_deg:
        printed: "180"
        unit: deg
        quote: "all of the states related to the physical state θ are nearly in phase or 180o out of phase"
      mode_11_theta3_phase_deg:
        printed: "145"
        unit: deg
        quote: "θ3 in Mode 11 is 145o out of phase with θ0"
    notes: The table itself prints 145.7 for θ3 in Mode 11 (table_6_5); the prose truncates to 145.

  - id: prose_6_example_simulation
    kind: values
    title: Time scales quoted for the Eq 6-41 example simulation
    location: Sec. 6.5.6, pp. 128-129
    values:
      short_period_settling_time_s:
        printed: "1"
        unit: s
        quote: "the short period modal analysis of Subsection 6.5.4 showed a settling time of around one second"
      short_window_s:
        printed: "3"
        unit: s
        quote: "so Figure 6-19 shows three seconds of the example simulation to observe the transition from short period to phugoid dynamics"
    notes: >-
      Printed as words ("one", "three"). Fig 6-19's time axis runs 0 to 4 s (tick labels), not 3 s
      (as printed).

  - id: prose_6_distribution
    kind: values
    title: Turbulence intensity distributions of Sec. 6.5 and the wider distribution of Sec. 6.5.7
    location: Sec. 6.5.7, pp. 130-132
    values:
      baseline_mean_pct:
        printed: "3.5"
        unit: "%"
        quote: "The results shown so far in Section 6.5 have assumed a Gaussian distribution for the turbulence intensity with a mean of 3.5% turbulence and a standard deviation of 1% turbulence."
      baseline_std_dev_pct:
        printed: "1"
        unit: "%"
        quote: "a standard deviation of 1% turbulence"
      wide_mean_pct:
        printed: "3.5"
        unit: "%"
        quote: "A new probability density function is assumed for turbulence intensity, with a mean of 3.5% turbulence and a standard deviation of 2% turbulence."
      wide_std_dev_pct:
        printed: "2"
        unit: "%"
        quote: "a standard deviation of 2% turbulence"
      wide_split_phugoid_pairs:
        printed: "1"
        quote: "The new uncertain parameter distribution pushed one of the eigenvalue pairs to the real axis, thus splitting it into a convergent and a divergent mode."
      wide_stable_phugoid_modes:
        printed: "5"
        quote: "Figure 6-21 shows the longitudinal states for the five stable phugoid modes present in the expanded system under the wider distribution of turbulence intensity."
    notes: >-
      Fig 6-20's legend labels the two cases "Std Dev = 1" and "Std Dev = 2". "one" and "five" are
      printed as words. The text also says the short-period eigenvalues are "relatively unaffected"
      and some moved "a small amount in the direction of the negative real axis".

  - id: prose_6_trim_speed
    kind: values
    title: Flight speed of the tunnel tests and of the AVL trim (U0)
    location: Sec. 4.2.2, p. 68 (speed); Sec. 6.2, pp. 106-107 (AVL conditions)
    values:
      U0:
        printed: "13"
        unit: m/s
        quote: "All tests are run at an average speed of 13 m/s."
    notes: >-
      Chapter 6 prints no speed: it says the AVL model was obtained "under flight conditions (angle
      of attack, velocity, Reynolds number, etc.) similar to those used in the wind tunnel testing",
      and the only printed speed of that testing is the 13 m/s of Sec. 4.2.2 (dynamic tests of the
      GenMAV). The α rows of Tables 6-1..6-4 are w relative to this speed.

  # ------------------------------------------------------------------ figures
  - id: fig_6_1
    kind: figure
    title: Eigenvalues of parameterized system (all eigenvalues shown on left, zoomed in on phugoid eigenvalues on right)
    location: Figure 6-1, Sec. 6.3.1, p. 109
    content: plot
    panels:
      - name: left (all eigenvalues)
        axes:
          x: {label: "Real Axis", range: ["-6", "2"]}
          y: {label: "Imaginary Axis", range: ["-15", "15"]}
      - name: right (phugoid zoom)
        axes:
          x: {label: "Real Axis", range: ["-1.5", "1.5"]}
          y: {label: "Imaginary Axis", range: ["-1", "1"]}
    notes: >-
      Root locus of Eq 6-38 for I from 0 % to 10 %. No legend. Ranges are first and last tick labels
      (left x -6 -4 -2 0 2, y -15 ... 15; right x -1.5 ... 1.5, y -1 -0.5 0 0.5 1).
  - id: fig_6_2
    kind: figure
    title: Frequency and damping of modes of the parameterized system (short period - dashed, phugoid that becomes unstable - solid, phugoid that becomes stable - dash-dot)
    location: Figure 6-2, Sec. 6.3.1, p. 111
    content: plot
    panels:
      - name: left (damping)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Damping Ratio", range: ["-1", "1"]}
      - name: right (frequency)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Frequency (rad/s)", range: ["0", "16"]}
    legend: ["short period - dashed", "phugoid that becomes unstable - solid", "phugoid that becomes stable - dash-dot"]
    notes: >-
      Legend is given by the caption (line styles), no legend box legible. Ticks x 0 2 ... 10; damping
      -1 -0.5 0 0.5 1; frequency 0 2 ... 16. Caption joined by the OCR ("short period- dashed",
      "becomesstable"), repaired.
  - id: fig_6_3
    kind: figure
    title: Relative magnitude and phase of states in short period mode of parameterized system (u component - solid, α component - dashed, q component - dash-dot)
    location: Figure 6-3, Sec. 6.3.2, p. 111
    content: plot
    panels:
      - name: left (magnitude)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Magnitude", range: ["0", "16"]}
      - name: right (phase)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Phase (deg)", range: ["0", "200"]}
    legend: ["u component - solid", "α component - dashed", "q component - dash-dot"]
    notes: >-
      Relative to θ. Caption words joined by the OCR ("ofparameterized", "qcomponent"), repaired. Ticks magnitude
      0 2 ... 16, phase 0 50 100 150 200.
  - id: fig_6_4
    kind: figure
    title: Relative magnitude and phase of states in phugoid mode that becomes an divergent mode of the parameterized system (u component - solid, α component - dashed, q component - dash-dot)
    location: Figure 6-4, Sec. 6.3.2, p. 112
    content: plot
    panels:
      - name: left (magnitude)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Magnitude", range: ["-10", "80"]}
      - name: right (phase)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Phase (deg)", range: ["0", "200"]}
    legend: ["u component - solid", "α component - dashed", "q component - dash-dot"]
    notes: >-
      "an divergent" as printed. Caption words joined by the OCR ("andivergent", "αcomponent"),
      repaired. Ticks magnitude -10 0 ... 80, phase 0 ... 200.
  - id: fig_6_5
    kind: figure
    title: Relative magnitude and phase of states in phugoid mode that becomes a convergent mode of the parameterized system (u component - solid, α component - dashed, q component - dash-dot)
    location: Figure 6-5, Sec. 6.3.2, p. 113
    content: plot
    panels:
      - name: left (magnitude)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Magnitude", range: ["-10", "80"]}
      - name: right (phase)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Phase (deg)", range: ["0", "200"]}
    legend: ["u component - solid", "α component - dashed", "q component - dash-dot"]
    notes: >-
      Caption words joined by the OCR ("αcomponent"), repaired. Ticks magnitude -10 0 ... 80, phase
      0 ... 200.
  - id: fig_6_6
    kind: figure
    title: Eigenvalues of linearized parametric system (all eigenvalues shown on left, zoomed in on phugoid eigenvalues on right)
    location: Figure 6-6, Sec. 6.4.2, p. 115
    content: plot
    panels:
      - name: left (all eigenvalues)
        axes:
          x: {label: "Real Axis", range: ["-6", "2"]}
          y: {label: "Imaginary Axis", range: ["-15", "15"]}
      - name: right (phugoid zoom)
        axes:
          x: {label: "Real Axis", range: ["-1.5", "1.5"]}
          y: {label: "Imaginary Axis", range: ["-1", "1"]}
    notes: Root locus of Eq 6-40 for I from 0 % to 10 % (text). No legend.
  - id: fig_6_7
    kind: figure
    title: Frequency and damping of modes of the quadratic and linear parametric systems (quadratic - solid, linear - dashed)
    location: Figure 6-7, Sec. 6.4.2, p. 116
    content: plot
    panels:
      - name: left (damping)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Damping Ratio", range: ["-1", "1"]}
      - name: right (frequency)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Frequency (rad/s)", range: ["0", "16"]}
    legend: ["quadratic - solid", "linear - dashed"]
    notes: Legend from the caption (line styles). Caption words joined by the OCR ("parametricsystems"), repaired.
  - id: fig_6_8
    kind: figure
    title: Relative magnitude and phase of states in short period mode of the parameterized system (quadratic - solid, linear - dash-dot)
    location: Figure 6-8, Sec. 6.4.3, p. 116
    content: plot
    panels:
      - name: left (magnitude)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Magnitude", range: ["0", "16"]}
      - name: right (phase)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Phase (deg)", range: ["0", "200"]}
    legend: ["quadratic - solid", "linear - dash-dot"]
    notes: Caption words joined by the OCR ("theparameterized"), repaired. Legend from the caption.
  - id: fig_6_9
    kind: figure
    title: Relative magnitude and phase of states in phugoid mode that becomes an divergent mode of the parameterized system (quadratic - solid, linear - dash-dot)
    location: Figure 6-9, Sec. 6.4.3, p. 117
    content: plot
    panels:
      - name: left (magnitude)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Magnitude", range: ["-10", "80"]}
      - name: right (phase)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Phase (deg)", range: ["0", "200"]}
    legend: ["quadratic - solid", "linear - dash-dot"]
    notes: >-
      "an divergent" as printed; OCR joined "andivergent" and split "linear -dash-dot", repaired.
  - id: fig_6_10
    kind: figure
    title: Relative magnitude and phase of states in phugoid mode that becomes a convergent mode of the parameterized system (quadratic - solid, linear - dash-dot)
    location: Figure 6-10, Sec. 6.4.3, p. 118
    content: plot
    panels:
      - name: left (magnitude)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Magnitude", range: ["-10", "80"]}
      - name: right (phase)
        axes:
          x: {label: "Turbulence Intensity (%)", range: ["0", "10"]}
          y: {label: "Relative Phase (deg)", range: ["0", "200"]}
    legend: ["quadratic - solid", "linear - dash-dot"]
    notes: Caption words joined by the OCR ("aconvergent") and "linear -dash-dot" split, repaired.
  - id: fig_6_11
    kind: figure
    title: Average relative magnitude of modal components when using ninth order PC approximation
    location: Figure 6-11, Sec. 6.5.1, p. 119
    content: plot
    axes:
      x: {label: "Polynomial Order", range: ["0", "10"]}
      y: {label: "Average Relative Magnitude", range: ["0", "0.35"]}
    notes: >-
      Ticks x 0 2 4 6 8 10 (a ninth-order expansion has orders 0-9); y 0 0.05 ... 0.35. No legend. Text: "steadily
      declines with increasing order once the order passes four". Caption words joined by the OCR
      ("orderPC"), repaired.
  - id: fig_6_12
    kind: figure
    title: Average relative magnitude of modal components when using fifth order PC approximation
    location: Figure 6-12, Sec. 6.5.1, p. 120
    content: plot
    axes:
      x: {label: "Polynomial Order", range: ["0", "5"]}
      y: {label: "Average Relative Magnitude", range: ["0", "0.4"]}
    notes: Ticks x 0 1 2 3 4 5; y 0 0.05 ... 0.4. No legend. Caption words joined by the OCR ("orderPC"), repaired.
  - id: fig_6_13
    kind: figure
    title: Eigenvalues of PC expanded system (short period modes are shown on the left, and the phugoid modes are shown on the right)
    location: Figure 6-13, Sec. 6.5.2, p. 120
    content: plot
    panels:
      - name: left (short period)
        axes:
          x: {label: "Real Axis", range: ["-6", "2"]}
          y: {label: "Imaginary Axis", range: ["-15", "15"]}
      - name: right (phugoid)
        axes:
          x: {label: "Real Axis", range: ["-1.5", "1.5"]}
          y: {label: "Imaginary Axis", range: ["-1", "1"]}
    notes: >-
      Expanded-system eigenvalues plotted over those of the parametric system (text). No legend
      legible. Caption words joined by the OCR ("onthe"), repaired.
  - id: fig_6_14
    kind: figure
    title: Mean values of all 4 states for one short period mode
    location: Figure 6-14, Sec. 6.5.4, p. 123
    content: plot
    axes:
      x: {label: "Time (s)", range: ["0", "1.5"]}
      y: {label: null, range: ["-15", "5"]}
    legend: ["u (m/s)", "alpha (deg)", "q (deg/s)", "theta (deg)"]
    notes: No y label legible (units are in the legend). Ticks x 0 0.5 1 1.5; y -15 -10 -5 0 5.
  - id: fig_6_15
    kind: figure
    title: Mean and variance bounds of longitudinal states for all 6 short period modes
    location: Figure 6-15, Sec. 6.5.4, p. 124
    content: plot
    panels:
      - name: u
        axes:
          x: {label: "Time (s)", range: ["0", "1.5"]}
          y: {label: "u (m/s)", range: ["-0.5", "0.5"]}
        legend: ["Mean", "Variance Bounds"]
      - name: alpha
        axes:
          x: {label: "Time (s)", range: ["0", "1.5"]}
          y: {label: "alpha (deg)", range: ["-10", "10"]}
        legend: ["Mean", "Variance Bounds"]
      - name: q
        axes:
          x: {label: "Time (s)", range: ["0", "1.5"]}
          y: {label: "q (deg/s)", range: ["-200", "200"]}
        legend: ["Mean", "Variance Bounds"]
      - name: theta
        axes:
          x: {label: "Time (s)", range: ["0", "1.5"]}
          y: {label: "theta (deg)", range: ["-10", "10"]}
        legend: ["Mean", "Variance Bounds"]
    notes: >-
      Four panels in OCR order u, alpha, q, theta. Y labels split by the OCR ("u (m", "/s)",
      "al", "pha", ...), repaired. Caption words joined ("periodmodes"), repaired.
  - id: fig_6_16
    kind: figure
    title: Mean values of states for one phugoid mode
    location: Figure 6-16, Sec. 6.5.5, p. 125
    content: plot
    axes:
      x: {label: "Time (s)", range: ["0", "60"]}
      y: {label: null, range: ["-1", "1.5"]}
    legend: ["u (m/s)", "alpha (deg)", "q (deg/s)", "theta (deg)"]
    notes: No y label legible. Ticks x 0 10 ... 60; y -1 -0.5 0 0.5 1 1.5.
  - id: fig_6_17
    kind: figure
    title: Mean and variance bounds of longitudinal states for all 6 phugoid modes
    location: Figure 6-17, Sec. 6.5.5, p. 126
    content: plot
    panels:
      - name: u
        axes:
          x: {label: "Time (s)", range: ["0", "60"]}
          y: {label: "u (m/s)", range: ["-6", "6"]}
        legend: ["Mean", "Variance Bounds"]
      - name: alpha
        axes:
          x: {label: "Time (s)", range: ["0", "60"]}
          y: {label: "alpha (deg)", range: ["-0.2", "0.3"]}
        legend: ["Mean", "Variance Bounds"]
      - name: q
        axes:
          x: {label: "Time (s)", range: ["0", "60"]}
          y: {label: "q (deg/s)", range: ["-20", "20"]}
        legend: ["Mean", "Variance Bounds"]
      - name: theta
        axes:
          x: {label: "Time (s)", range: ["0", "60"]}
          y: {label: "theta (deg)", range: ["-20", "20"]}
        legend: ["Mean", "Variance Bounds"]
    notes: Four panels in OCR order u, alpha, q, theta.
  - id: fig_6_18
    kind: figure
    title: Mean and variance bounds of all states for example simulation
    location: Figure 6-18, Sec. 6.5.6, p. 129
    content: plot
    panels:
      - name: u
        axes:
          x: {label: "Time (s)", range: ["0", "100"]}
          y: {label: "u (m/s)", range: ["-3", "3"]}
      - name: alpha
        axes:
          x: {label: "Time (s)", range: ["0", "100"]}
          y: {label: "alpha (deg)", range: ["-2", "5"]}
      - name: q
        axes:
          x: {label: "Time (s)", range: ["0", "100"]}
          y: {label: "q (deg/s)", range: ["-40", "30"]}
      - name: theta
        axes:
          x: {label: "Time (s)", range: ["0", "100"]}
          y: {label: "theta (deg)", range: ["-10", "15"]}
    notes: >-
      Simulation from the Eq 6-41 initial condition. No legend legible. The text introducing it
      cites "Figure ??" (broken reference, as printed).
  - id: fig_6_19
    kind: figure
    title: Mean and variance bounds of all states for example simulation
    location: Figure 6-19, Sec. 6.5.6, p. 130
    content: plot
    panels:
      - name: u
        axes:
          x: {label: "Time (s)", range: ["0", "4"]}
          y: {label: "u (m/s)", range: ["-2", "3"]}
      - name: alpha
        axes:
          x: {label: "Time (s)", range: ["0", "4"]}
          y: {label: "alpha (deg)", range: ["-2", "5"]}
      - name: q
        axes:
          x: {label: "Time (s)", range: ["0", "4"]}
          y: {label: "q (deg/s)", range: ["-40", "30"]}
      - name: theta
        axes:
          x: {label: "Time (s)", range: ["0", "4"]}
          y: {label: "theta (deg)", range: ["-5", "15"]}
    notes: >-
      Same simulation as Fig 6-18, short window; the caption is identical to Fig 6-18's. The text
      says it "shows three seconds", the tick labels run 0 1 2 3 4. No legend legible.
  - id: fig_6_20
    kind: figure
    title: Eigenvalues of expanded system using two distributions of turbulence intensity
    location: Figure 6-20, Sec. 6.5.7, p. 131
    content: plot
    panels:
      - name: left (short period)
        axes:
          x: {label: "Real Axis", range: ["-4.5", "-3"]}
          y: {label: "Imaginary Axis", range: ["-15", "15"]}
        legend: ["Std Dev = 1", "Std Dev = 2"]
      - name: right (phugoid)
        axes:
          x: {label: "Real Axis", range: ["-0.6", "0.6"]}
          y: {label: "Imaginary Axis", range: ["-1", "1"]}
        legend: ["Std Dev = 1", "Std Dev = 2"]
    notes: >-
      Ticks left x -4.5 -4 -3.5 -3, y -15 ... 15; right x -0.6 ... 0.6, y -1 -0.5 0 0.5 1. Caption
      words joined by the OCR ("turbulenceintensity"), repaired.
  - id: fig_6_21
    kind: figure
    title: Mean and variance bounds of longitudinal states for all stable phugoid modes, given a wider distribution of turbulence intensity
    location: Figure 6-21, Sec. 6.5.7, p. 132
    content: plot
    panels:
      - name: u
        axes:
          x: {label: "Time (s)", range: ["0", "60"]}
          y: {label: "u (m/s)", range: ["-6", "6"]}
        legend: ["Mean", "Variance Bounds"]
      - name: alpha
        axes:
          x: {label: "Time (s)", range: ["0", "60"]}
          y: {label: "alpha (deg)", range: ["-0.6", "0.6"]}
        legend: ["Mean", "Variance Bounds"]
      - name: q
        axes:
          x: {label: "Time (s)", range: ["0", "60"]}
          y: {label: "q (deg/s)", range: ["-20", "20"]}
        legend: ["Mean", "Variance Bounds"]
      - name: theta
        axes:
          x: {label: "Time (s)", range: ["0", "60"]}
          y: {label: "theta (deg)", range: ["-20", "20"]}
        legend: ["Mean", "Variance Bounds"]
    notes: >-
      The list of figures titles it "Effect of turbulence intensity distribution on phugoid modes".
      Five stable phugoid modes (σ = 2 %). Caption words joined by the OCR ("phugoidmodes"),
      repaired.

# Errata: where the printed value above is wrong, the correction the report compares
# against and the evidence for it (format: README.md). The entries keep the printed value.
errata:
  - id: E6.1
    entry: eq_6_40
    item: "B(3,1)"
    printed: "13.7980"
    corrected: "3.798"
    evidence: >-
      Spurious leading digit. The elevator column does not depend on the intensity, so linearizing Eq
      6-38 cannot change it: Eq 6-36 prints 3.798, Eq 6-38 prints 3.7980 and the longitudinal block of
      Eq 8-2, otherwise identical digit for digit to Eq 6-40, prints 3.798. The Eq 8-9 LQR gains are
      reproduced to four figures with 3.798 (and the Chapter 8 lateral sign fix) and miss by up to 350 %
      with 13.798.
