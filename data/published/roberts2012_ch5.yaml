# Roberts (2012), Chapter 5 "Polynomial Chaos Theory" (pp. 76-97): published items for comparison only.
# Transcribed as printed (OCR seed). The chapter's equations (Eq 5-1 ... 5-27) are symbolic and carry no
# printed numerical values; the checkable numbers are Table 5-1, the prose of Sec. 5.4.2.3 and the six
# example figures. Eq 5-17 and Eq 5-26 are listed (kind `formula`, not transcribed) because the errata
# at the end correct them. Figures 5-1 ... 5-6 show "an example system" that the text does not identify further.
# Figures: `range` is [first, last] tick label legible in the OCR; OCR joins words at line breaks in
# captions and splits axis labels, both repaired (noted per entry).
source: roberts2012
entries:
  - id: table_5_1
    kind: table
    title: Common distributions and associated basis polynomials
    location: Table 5-1, Sec. 5.2, p. 79
    columns: [probability_distribution, orthogonal_polynomials]
    rows:
      - ["Gaussian", "Hermite"]
      - ["Uniform", "Legendre"]
      - ["Beta", "Jacobi"]
      - ["Gamma", "Laguerre"]
    notes: >-
      Text cells. Printed column headers "Probability Distribution" and "Set of Orthogonal
      Polynomials". The OCR runs the table into one line ("Gaussian HermiteUniform LegendreBeta
      JacobiGamma Laguerre"); split at the capitals. The text introducing the table cites it as
      "Table 5.2" (as printed; the only table of the chapter is Table 5-1).

  - id: prose_5_monte_carlo
    kind: values
    title: Monte Carlo runs against the mean +/- 3 sigma bounds of Fig 5-2
    location: Sec. 5.4.2.3, pp. 91-92
    values:
      monte_carlo_runs:
        printed: "100"
        quote: "The above example is overlaid on the state time histories of 100 Monte Carlo runs of a PCE system that uses a Gaussian distribution for the uncertain parameter."
      expected_fraction_inside_if_gaussian_pct:
        printed: "99.7"
        unit: "%"
        quote: "If the state u were Gaussian, then it would be expected that 99.7% of the Monte Carlo runs would lie within the bounds defined from the state mean and variance"
      runs_outside_bounds:
        printed: "3"
        quote: "yet three of the 100 Monte Carlo runs lie outside these bounds"
      bound_width_sigma:
        printed: "3"
        quote: "In many cases, a plot of mean plus or minus three standard deviations will give useful information about the modal evolution of the physical states."
    notes: >-
      "three" is printed as a word; stored as "3" (exact count, not a rounded value). The bounds are
      the "Variance Bounds" of Figs 5-1/5-2, i.e. mean +/- 3 standard deviations (also called "3-σ
      bounds" in the discussion of Fig 5-5).

  - id: prose_5_example_modes
    kind: values
    title: Mode numbers of the example expanded system shown in Figs 5-5 and 5-6
    location: Sec. 5.4.2.3, pp. 94-96
    values:
      fig_5_5_mode_a:
        printed: "7"
        quote: "Figure 5-5 shows an example of the 3-σ bounds of a single state under two different modes, Mode 7 and Mode 11, of an example expanded system."
      fig_5_5_mode_b:
        printed: "11"
        quote: "Mode 7 and Mode 11"
      fig_5_6_mode_a:
        printed: "3"
        quote: "Figure 5-6 shows the mean and variance of a single state under two different modes, Mode 3 and Mode 6, of an example expanded system."
      fig_5_6_mode_b:
        printed: "6"
        quote: "Mode 3 and Mode 6"
    notes: >-
      Exact labels, not measured values. Text: in Mode 7 the q variance "seems to approach zero
      during each cycle", Mode 11 shows "a large difference between the 3-σ bounds"; the θ state in
      Mode 3 has "very little change in the variance compared to large changes in the mean, while
      Mode 6 shows the opposite". Sec. 5.4.2 also states that a system of n states expanded to order
      p has "n × (p + 1) states", whereas Eq 5-20 prints x ∈ R(n∗p) (as printed, no number to store).

  - id: fig_5_1
    kind: figure
    title: Example of time evolution of mean and variance bounds
    location: Figure 5-1, Sec. 5.4.2.3, p. 92
    content: plot
    axes:
      x: {label: "Time (s)", range: ["0", "60"]}
      y: {label: "U (m/s)", range: ["-6", "4"]}
    legend: ["Mean", "Variance Bounds"]
    notes: >-
      Ranges are the first and last tick labels (x 0 10 ... 60; y -6 -4 ... 4). OCR splits the y
      label over three lines ("U (", "m/s", ")") and runs the legend together ("MeanVariance Bounds").
  - id: fig_5_2
    kind: figure
    title: Comparison of mean and variance bounds to Monte Carlo runs
    location: Figure 5-2, Sec. 5.4.2.3, p. 92
    content: plot
    axes:
      x: {label: "Time (s)", range: ["0", "60"]}
      y: {label: "U (m/s)", range: ["-8", "6"]}
    legend: ["Mean", "Variance Bounds", "MC Runs"]
    notes: >-
      Ticks x 0 10 ... 60; y -8 -6 ... 6. 100 Monte Carlo runs overlaid, three outside the bounds
      (prose_5_monte_carlo).
  - id: fig_5_3
    kind: figure
    title: Mean, variance, and skewness of state under one mode of expanded system
    location: Figure 5-3, Sec. 5.4.2.3, p. 93
    content: plot
    axes:
      x: {label: "Time (s)", range: ["0", "40"]}
      y: {label: "U (m/s)", range: ["-15", "5"]}
    legend: ["Mean", "Variance", "Skewness"]
    notes: >-
      Ticks x 0 10 20 30 40; y -15 -10 -5 0 5. Caption words joined in the OCR ("expandedsystem"),
      repaired.
  - id: fig_5_4
    kind: figure
    title: Example of initial uncertainty in expanded system modal analysis
    location: Figure 5-4, Sec. 5.4.2.3, p. 94
    content: plot
    axes:
      x: {label: "Time (s)", range: ["0", "1.4"]}
      y: {label: "Q (deg/s)", range: ["-50", "150"]}
    legend: ["Mean", "Variance Bounds"]
    notes: >-
      Ticks x 0 0.2 ... 1.4; y -50 0 50 100 150. Y label split by the OCR ("Q (", "deg/", "s)").
  - id: fig_5_5
    kind: figure
    title: Example of variation in state uncertainty between modes of expanded system
    location: Figure 5-5, Sec. 5.4.2.3, p. 95
    content: plot
    axes:
      x: {label: "Time (s)", range: ["0", "40"]}
      y: {label: "Q Variance Bounds (deg/s)", range: ["-20", "20"]}
    legend: ["Mode 7", "Mode 11"]
    notes: >-
      Ticks x 0 10 20 30 40; y -20 -15 ... 20. Caption words joined in the OCR ("expandedsystem"),
      repaired. The list of figures words it "Variation in state uncertainty between modes of
      expanded system".
  - id: fig_5_6
    kind: figure
    title: Example of variation of means and variances between modes of expanded system
    location: Figure 5-6, Sec. 5.4.2.3, p. 95
    content: plot
    axes:
      x: {label: "Time (s)", range: ["0", "1.4"]}
      y: {label: "Theta (deg)", range: ["-1", "1.5"]}
    legend: ["Mode 3 − Mean", "Mode 3 − Variance", "Mode 6 − Mean", "Mode 6 − Variance"]
    notes: >-
      Ticks x 0 0.2 ... 1.4; y -1 -0.5 0 0.5 1 1.5. Y label split by the OCR ("The", "ta (", "deg)").
      Caption words joined in the OCR ("expandedsystem"), repaired.

  - id: eq_5_17
    kind: formula
    title: Galerkin projection of the expanded system
    location: Eq 5-17
    notes: Symbolic; listed as the subject of erratum E5.1 (its denominator).

  - id: eq_5_26
    kind: formula
    title: Variance of a state from its expansion coefficients
    location: Eq 5-26
    notes: Symbolic; listed as the subject of erratum E5.2.

# Errata: where the printed value above is wrong, the correction the report compares
# against and the evidence for it (format: README.md). The entries keep the printed value.
errata:
  - id: E5.1
    entry: eq_5_17
    item: "Galerkin denominator"
    kind: text
    printed: "⟨(Δ)²⟩"
    corrected: "⟨φ_k²⟩"
    evidence: >-
      Galerkin projection onto φ_k divides by the norm of the test function φ_k, not by the second
      moment of the random parameter. For probabilists' Hermite polynomials the two coincide for k ≤ 1
      (⟨ξ²⟩ = ⟨φ_0²⟩ = ⟨φ_1²⟩ = 1), so for a model linear in the intensity the printed form is harmless;
      with physicists' Hermite polynomials (⟨Δ²⟩ = 1/2) it doubles every expanded eigenvalue, which Fig
      6-13 (expanded eigenvalues on top of the parametric loci) rules out.

  - id: E5.2
    entry: eq_5_26
    item: "variance of a state"
    kind: text
    printed: "E[x²] = Σ x_i²"
    corrected: "Var x = Σ_{k≥1} x_k²⟨φ_k²⟩"
    evidence: >-
      Σ x_i² is the second moment only for an orthonormal basis. With the monic Hermite basis He_k that
      Chapter 5 writes down, ⟨He_k²⟩ = k!, and the printed rule misstates single 3σ values by up to 30 %
      (the θ bound of the Eq 6-41 example at 10 s) while changing the plotted envelopes by ≤ 0.5 %. The
      Section 6.5.5 statement that the variance of θ is the sum of the squares of states 20–24 inherits
      the slip.
