source: roberts2012
entries:
  - id: eq_8_1
    kind: matrices
    title: Full-state AVL model of the GenMAV
    location: Eq 8-1, Section 8.1
    states: [u, w, q, theta, v, p, r, phi, psi]
    inputs: [delta_elev, delta_ail, delta_rudd]
    matrices:
      A:
        - ["-0.0232", "0.9007", "-2.515", "-9.81", "0", "0", "0", "0", "0"]
        - ["-1.0483", "-2.9010", "12.31", "0", "0", "0", "0", "0", "0"]
        - ["0.7266", "-17.93", "-6.222", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "1", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "-0.2187", "2.549", "-12.70", "9.81", "0"]
        - ["0", "0", "0", "0", "-38.93", "-23.69", "-15.27", "0", "0"]
        - ["0", "0", "0", "0", "-0.4904", "2.402", "-1.189", "0", "0"]
        - ["0", "0", "0", "0", "0", "1", "0", "0", "0"]
        - ["0", "0", "0", "0", "0", "0", "1", "0", "0"]
      B:
        - ["-0.0105", "-8.346e-10", "-5.807e-11"]
        - ["0.1302", "-6.761e-9", "4.106e-11"]
        - ["3.798", "5.724e-9", "2.266e-9"]
        - ["0", "0", "0"]
        - ["4.170e-10", "4.926e-3", "-2.521e-2"]
        - ["9.448e-8", "-2.871", "-0.1903"]
        - ["-1.722e-8", "-0.2607", "0.7774"]
        - ["0", "0", "0"]
        - ["0", "0", "0"]
    notes: >
      Printed signs of A(p,r) = −15.27 and A(r,p) = 2.402 kept (the Eq 8-9 gains need both
      flipped; argued in the report). OCR printed "× 10−10" etc.; written here as e-notation.
  - id: eq_8_2
    kind: matrices
    title: Parametric full-state model (A = A0 + I·A1)
    location: Eq 8-2, Section 8.1
    states: [u, w, q, theta, v, p, r, phi, psi]
    inputs: [delta_elev, delta_ail, delta_rudd]
    matrices:
      A0:
        - ["-0.02798", "1.045", "-2.515", "-9.81", "0", "0", "0", "0", "0"]
        - ["-1.216", "-3.250", "12.31", "0", "0", "0", "0", "0", "0"]
        - ["0.6060", "-15.97", "-6.222", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "1", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "-0.2187", "2.549", "-12.70", "9.81", "0"]
        - ["0", "0", "0", "0", "-38.93", "-23.69", "-15.27", "0", "0"]
        - ["0", "0", "0", "0", "-0.4904", "2.402", "-1.189", "0", "0"]
        - ["0", "0", "0", "0", "0", "1", "0", "0", "0"]
        - ["0", "0", "0", "0", "0", "0", "1", "0", "0"]
      A1:
        - ["0.003352", "-0.1107", "0", "0", "0", "0", "0", "0", "0"]
        - ["0.1292", "0.2448", "0", "0", "0", "0", "0", "0", "0"]
        - ["-0.03324", "0.5494", "0", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "0.0219", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "3.893", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "0.0490", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "0", "0", "0", "0", "0"]
      B:
        - ["-0.0105", "-8.346e-10", "-5.807e-11"]
        - ["0.1302", "-6.761e-9", "4.106e-11"]
        - ["3.798", "5.724e-9", "2.266e-9"]
        - ["0", "0", "0"]
        - ["4.170e-10", "4.926e-3", "-2.521e-2"]
        - ["9.448e-8", "-2.871", "-0.1903"]
        - ["-1.722e-8", "-0.2607", "0.7774"]
        - ["0", "0", "0"]
        - ["0", "0", "0"]
    notes: >
      Printed as entries "c + d I" (e.g. "−0.02798 + 0.003352I", "1.045 − 0.1107I"), split
      here into A0 and A1. I has mean 0 % and standard deviation 1 % (Section 8.1).
  - id: eq_8_8
    kind: matrices
    title: LQR weighting matrices
    location: Eq 8-8, Section 8.2
    states: [int_psi, u, w, q, theta, v, p, r, phi, psi]
    inputs: [delta_elev, delta_ail, delta_rudd]
    matrices:
      Q:
        - ["1.5", "0", "0", "0", "0", "0", "0", "0", "0", "0"]
        - ["0", "1", "0", "0", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "1", "0", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "0", "1", "0", "0", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "1", "0", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "0", "1", "0", "0", "0", "0"]
        - ["0", "0", "0", "0", "0", "0", "1", "0", "0", "0"]
        - ["0", "0", "0", "0", "0", "0", "0", "1", "0", "0"]
        - ["0", "0", "0", "0", "0", "0", "0", "0", "1", "0"]
        - ["0", "0", "0", "0", "0", "0", "0", "0", "0", "0"]
      R:
        - ["1", "0", "0"]
        - ["0", "1", "0"]
        - ["0", "0", "1"]
    notes: >
      Q is printed with ellipses (first row "1.5 0 0 ··· 0", a unit diagonal, last row and
      column zero); expanded here to the 10 × 10 matrix of the supplemented state of
      Eq 8-4 (integral of ψ first, ψ last).
  - id: eq_8_9
    kind: matrices
    title: LQR tracking gains
    location: Eq 8-9, Section 8.2
    states: [u, w, q, theta, v, p, r, phi, psi]
    inputs: [delta_elev, delta_ail, delta_rudd]
    matrices:
      Kff:
        - ["-2.169e-8"]
        - ["-0.3502"]
        - ["1.174"]
      K:
        - ["-0.1181", "-0.3737", "0.4149", "5.325", "4.959e-9", "6.299e-9", "-5.356e-8", "-2.060e-8", "-6.847e-8"]
        - ["-5.548e-9", "-5.225e-9", "1.303e-9", "4.707e-8", "2.008e-2", "-8.013e-2", "-0.2433", "-0.8898", "-1.1402"]
        - ["5.053e-9", "-7.239e-9", "2.120e-9", "9.983e-8", "-0.1723", "-0.1322", "2.121", "1.755", "3.748"]
    notes: >
      K is printed in two blocks (columns u…θ, then "· · ·" and v…ψ); joined here. K(1,1)
      = −0.1181 as printed (a digit error for −0.1810, argued in the report). "× 10−8"
      written as e-notation.
  - id: table_8_1
    kind: table
    title: Probabilities calculated for collision example of path evaluation algorithm
    location: Table 8-1, Section 8.3
    columns: [probability, value]
    rows:
      - ["P(NF1)", "0.0561"]
      - ["P(NF2)", "0.3566"]
      - ["P(NF3)", "0.0543"]
      - ["P(RFP)", "0.8603"]
      - ["P(NF2 | NF1)", "0.0000"]
      - ["P(NF3 | NF1)", "0.0000"]
      - ["P(RFP | NF1)", "0.0000"]
      - ["P(NF3 | NF2)", "0.0622"]
      - ["P(RFP | NF2)", "0.8471"]
      - ["P(RFP | NF3)", "0.0000"]
      - ["P(NF3 | NF2 ∩ NF1)", "0.0000"]
      - ["P(RFP | NF2 ∩ NF1)", "0.0000"]
      - ["P(RFP | NF3 ∩ NF1)", "0.0000"]
      - ["P(RFP | NF3 ∩ NF2)", "0.0000"]
      - ["P(RFP | NF3 ∩ NF2 ∩ NF1)", "0.0000"]
      - ["P(success)", "0.5582"]
    notes: >
      The text calls it "Table 8.3". OCR ran the rows together ("P(NF1) 0.0561P(NF2) …");
      split at each "P(". As printed, Eq 8-11 with these values gives
      0.8603 − 0 − 0.8471·0.3566 − 0 + 0 + 0 + 0 − 0 = 0.5582.
  - id: table_8_2
    kind: table
    title: Probabilities calculated for sensing example of path evaluation algorithm
    location: Table 8-2, Section 8.4
    columns: [probability, value]
    rows:
      - ["P(S1)", "0.9826"]
      - ["P(S2)", "0.9363"]
      - ["P(S3)", "0.3551"]
      - ["P(S4)", "0.9999"]
      - ["P(S2 | S1)", "0.9412"]
      - ["P(S3 | S1)", "0.2854"]
      - ["P(S4 | S1)", "1.0000"]
      - ["P(S3 | S2)", "0.2651"]
      - ["P(S4 | S2)", "1.0000"]
      - ["P(S4 | S3)", "0.0000"]
      - ["P(S3 | S2 ∩ S1)", "0.2726"]
      - ["P(S4 | S2 ∩ S1)", "1.0000"]
      - ["P(S4 | S3 ∩ S1)", "0.0000"]
      - ["P(S4 | S3 ∩ S2)", "0.0000"]
      - ["P(S4 | S3 ∩ S2 ∩ S1)", "0.0000"]
      - ["P(success)", "0.0000"]
    notes: >
      The text calls it "Table 8.4". OCR ran the rows together; split at each "P(".
      Eq 8-13's partial success 0.9248 = P(S4 | S2 ∩ S1)·P(S2 | S1)·P(S1) = 1·0.9412·0.9826.
  - id: prose_8_model
    kind: values
    title: Model and expansion of Section 8.1
    location: Section 8.1
    values:
      turbulence_intensity_mean_pct: {printed: "0", unit: "%", quote: "The parameter I is assumed to have a mean of 0%"}
      turbulence_intensity_sd_pct: {printed: "1", unit: "%", quote: "and a standard deviation of 1%"}
      hermite_order: {printed: "fifth", unit: "1", quote: "using Hermite polynomials up to the fifth order"}
      expanded_states: {printed: "54", unit: "1", quote: "The resulting system has 54 states and 18 control inputs"}
      expanded_inputs: {printed: "18", unit: "1", quote: "The resulting system has 54 states and 18 control inputs"}
      turbulence_rule_ratio: {printed: "one-tenth", unit: "1", quote: "the first order term in turbulence is roughly one-tenth the size of the zeroth order term and of the opposite sign"}
  - id: prose_8_collision
    kind: values
    title: Collision example counts
    location: Section 8.3
    values:
      obstacles_kept: {printed: "3", unit: "1", quote: "only 3 obstacles and the desired final position have a user set threshold of probability for conflict"}
      obstacles_ignored: {printed: "two", unit: "1", quote: "the two remaining obstacles are ignored"}
  - id: prose_8_sensing
    kind: values
    title: Sensing example bounds and partial success
    location: Section 8.4
    values:
      targets: {printed: "four", unit: "1", quote: "The four boxes in Figure 8-9 represent sensing targets"}
      roll_min_rad: {printed: "-0.2", unit: rad, quote: "the allowable aircraft roll angle will range from -0.2 to +0.2 radians"}
      roll_max_rad: {printed: "+0.2", unit: rad, quote: "from -0.2 to +0.2 radians"}
      roll_min_deg: {printed: "-11.5", unit: deg, quote: "(-11.5 to +11.5 degrees)"}
      roll_max_deg: {printed: "+11.5", unit: deg, quote: "(-11.5 to +11.5 degrees)"}
      target_3_y_bound_a_m: {printed: "-83", unit: m, quote: "within the bounds of sensing target 3 (-83m to -93m)"}
      target_3_y_bound_b_m: {printed: "-93", unit: m, quote: "within the bounds of sensing target 3 (-83m to -93m)"}
      target_4_y_min_m: {printed: "-10", unit: m, quote: "the bounds on lateral position at sensing target 4 (-10m to +10m)"}
      target_4_y_max_m: {printed: "+10", unit: m, quote: "the bounds on lateral position at sensing target 4 (-10m to +10m)"}
      partial_success: {printed: "0.9248", unit: "1", quote: "P(partialsuccess) = P(S4 ∩ S2 ∩ S1) = P(S4 | S2 ∩ S1)P(S2 | S1)P(S1) = 0.9248"}
  - id: fig_8_1
    kind: figure
    title: Block diagram of LQR tracking controller
    location: Figure 8-1
    content: diagram
    notes: "Blocks ∫, Kff, P, K with summing junctions (signs + +, − −); signals r, ψ, y."
  - id: fig_8_2
    kind: figure
    title: Environment and vehicle mean path
    location: Figure 8-2
    content: plot
    axes: {x: {label: "X Position", range: ["0", "800"]}, y: {label: "Y Position", range: ["-200", "400"]}}
  - id: fig_8_3
    kind: figure
    title: Probability density functions at all possible collisions
    location: Figure 8-3
    content: plot
    axes: {x: {label: "X Position", range: ["0", "800"]}, y: {label: "Y Position", range: ["-200", "400"]}}
  - id: fig_8_4
    kind: figure
    title: Joint pdf of φ and y position conditional on aircraft at xPOI1
    location: Figure 8-4
    content: plot
    notes: No axis text survives in the OCR.
  - id: fig_8_5
    kind: figure
    title: Renormalized joint pdf of φ and y position conditional on conflict with NF1
    location: Figure 8-5
    content: plot
    notes: No axis text survives in the OCR.
  - id: fig_8_6
    kind: figure
    title: Lateral position pdfs at NF2, NF3, and desired final position conditional upon conflict with NF1
    location: Figure 8-6
    content: plot
    axes: {x: {label: "X Position", range: ["200", "700"]}, y: {label: "Y Position", range: ["-100", "300"]}}
  - id: fig_8_7
    kind: figure
    title: Lateral position pdf at NF3 and desired final position conditional upon conflict with NF2
    location: Figure 8-7
    content: plot
    axes: {x: {label: "X Position", range: ["200", "700"]}, y: {label: "Y Position", range: ["-100", "300"]}}
  - id: fig_8_8
    kind: figure
    title: Lateral position pdf at desired final position conditional upon conflict with NF3
    location: Figure 8-8
    content: plot
    axes: {x: {label: "X Position", range: ["200", "700"]}, y: {label: "Y Position", range: ["-100", "300"]}}
  - id: fig_8_9
    kind: figure
    title: Environment and vehicle mean path
    location: Figure 8-9
    content: plot
    axes: {x: {label: "X Position", range: ["0", "1200"]}, y: {label: "Y Position", range: ["-400", "400"]}}
  - id: fig_8_10
    kind: figure
    title: Longitudinal positions most likely to result in successful sensing
    location: Figure 8-10
    content: plot
    axes: {x: {label: "X Position", range: ["0", "1200"]}, y: {label: "Y Position", range: ["-400", "400"]}}
  - id: fig_8_11
    kind: figure
    title: PDF of aircraft lateral position and roll angle at xPOI1 (3-D plot on left, contour plot on right)
    location: Figure 8-11
    content: plot
    axes: {x: {label: "Roll Angle (deg)", range: ["-0.3", "0.3"]}, y: {label: "Y Position (m)", range: ["-10", "10"]}}
    notes: Axis ranges of the contour panel; the 3-D panel's text did not survive.
  - id: fig_8_12
    kind: figure
    title: PDF of aircraft lateral position and roll angle at xPOI3 (3-D plot on left, contour plot on right)
    location: Figure 8-12
    content: plot
    axes: {x: {label: "Roll Angle (deg)", range: ["-40", "60"]}, y: {label: "Y Position (m)", range: ["-105", "-65"]}}
  - id: fig_8_13
    kind: figure
    title: PDF of aircraft lateral position and roll angle at xPOI4 conditional upon successful sensing of target 3 (3-D plot on left, contour plot on right)
    location: Figure 8-13
    content: plot
    axes: {x: {label: "Roll Angle (deg)", range: ["-2", "4"]}, y: {label: "Y Position (m)", range: ["-29", "-23"]}}

# Errata: where the printed value above is wrong, the correction the report compares
# against and the evidence for it (format: README.md). The entries keep the printed value.
errata:
  - id: E8.1
    entry: eq_8_1
    item: "A(p,r)"
    printed: "-15.27"
    corrected: "15.27"
    evidence: &lateral_sign_evidence >-
      Sign error of L_r = A(p,r) and N_p = A(r,p), printed identically in Eq 8-1 and Eq 8-2. (1) The Eq
      8-9 gains: a free least-squares fit of all six p- and r-column entries to the printed lateral
      gains moves exactly these two, to −1.000× their printed values, and leaves the rest unchanged;
      with the flip the CARE on Eq 8-2 at I = 0 reproduces 28 of 30 printed gains to four figures,
      without it the maximum relative gain error is 87. (2) Physics: the printed lateral block has
      eigenvalues {2.90, 0.507, 0, −14.25 ± 7.47j} (unstable, no Dutch roll); the flipped one {−20.83
      roll, −1.96 ± 8.31j Dutch roll, −0.347 spiral, 0 heading}, with L_r > 0 and N_p < 0 as for any
      conventional aircraft (ch8_lateral_modes). (3) The PC closed loop of Eq 8-10 with the printed
      gains has max Re λ = +1.87 with the printed signs and −0.190 with the flip, so the printed Eq 8-2
      cannot be the model that was simulated (ch8_lqr_design).

  - id: E8.2
    entry: eq_8_1
    item: "A(r,p)"
    printed: "2.402"
    corrected: "-2.402"
    evidence: *lateral_sign_evidence

  - id: E8.3
    entry: eq_8_2
    item: "A0(p,r)"
    printed: "-15.27"
    corrected: "15.27"
    evidence: *lateral_sign_evidence

  - id: E8.4
    entry: eq_8_2
    item: "A0(r,p)"
    printed: "2.402"
    corrected: "-2.402"
    evidence: *lateral_sign_evidence

  - id: E8.5
    entry: eq_8_9
    item: "K(1,u)"
    printed: "-0.1181"
    corrected: "-0.1810"
    evidence: >-
      Digit error (transposition −0.1810 → −0.1181). The CARE on the model that reproduces the other 29
      gains to four figures gives −0.18095 (the printed Eq 6-40) or −0.1806 (Eq 6-40 regenerated by the
      Chapter 4–6 chain). No single change to a longitudinal A or B entry, or to Q(u,u), moves K(1,u)
      alone: every such change also moves K(1,w), K(1,q) and K(1,θ), which already match to four
      figures.

  - id: E8.6
    entry: eq_8_9
    item: "design model"
    kind: text
    printed: "Eq 8-1"
    corrected: "Eq 8-2 at I = 0"
    evidence: >-
      Section 8.2 says the controller was designed on Eq 8-1, but Eq 8-1's AVL longitudinal block gives
      K(1,·) = [−0.1933, −0.3903, 0.3995, 5.402] (maximum relative error 0.64 over the gains); Eq 8-2 at
      its mean I = 0 (Eq 6-40 at 3.5 % with B(3,1) = 3.798) reproduces them.
