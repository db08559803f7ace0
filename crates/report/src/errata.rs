//! Discrepancies attributed to the publications, with their evidence.
//!
//! Each erratum names the published item it corrects (the entry id and the
//! item string the comparison produces), the printed and the corrected value,
//! and the evidence: which other printed table or equation contradicts the
//! printed value, and which recomputation shows it. The transcription in
//! `data/published/` keeps the printed value; only the comparison uses the
//! correction, and the report shows both.

/// One erratum.
#[derive(Debug, Clone, Copy)]
pub struct Erratum {
    pub id: &'static str,
    /// Published entry id.
    pub entry: &'static str,
    /// The compared item (as [`super::context::Context::compare`] names it).
    pub item: &'static str,
    pub printed: &'static str,
    pub corrected: &'static str,
    /// The argument, with the numbers that make it.
    pub evidence: &'static str,
}

/// Errata of Chapter 4 (Tables 4-6…4-16 and the prose of Section 4.1).
pub const CHAPTER_4: &[Erratum] = &[
    Erratum {
        id: "E4.1",
        entry: "table_4_6",
        item: "Mean: lift_curve_slope_N_per_deg",
        printed: "0.5134",
        corrected: "0.5314",
        evidence: "Transposed digits. The four slopes printed in the same table (0.5210, 0.5439, 0.5111, \
0.5496) average to 0.53140, and Table 4-7 uses 0.531 for the same configuration. The σ = 0.0183 printed \
beside it is their sample standard deviation (the population value would be 0.0159).",
    },
    Erratum {
        id: "E4.2",
        entry: "table_4_13",
        item: "a*td: CL",
        printed: "4.44e-5",
        corrected: "4.44e-4",
        evidence: "Exponent typo in the natural sweep model. Two entries of the coded Table 4-14 depend on it: \
the coded α–θ̇ term 4.44e-2 is h_α·h_θ̇·b = 100·b, and the coded α term 0.627 = 10·(0.0723 + 15·(−3.06e-4) + \
10·(−5.85e-5) − 10·b) needs b = 4.44e-4 (b = 4.44e-5 would give 0.667). The same term of the dihedral model \
is 5.37e-4. The regression on the reconstructed data returns 4.44e-4.",
    },
    Erratum {
        id: "E4.3",
        entry: "table_4_14",
        item: "td: CM",
        printed: "-1.23e-3",
        corrected: "-1.23e-2",
        evidence: "Exponent typo in the coded sweep model. From the natural Table 4-13, the coded θ̇ term is \
h_θ̇·(b_θ̇ + c_α̇·b_α̇θ̇) = 10·(−5.80e-3 + 10·4.57e-4) = −1.230e-2, the same mantissa. The natural θ̇ value is \
confirmed by the coded intercept (−0.114); the alternative natural value that would give −1.23e-3 shifts the \
intercept to −0.125.",
    },
    Erratum {
        id: "E4.4",
        entry: "table_4_16",
        item: "G: CL",
        printed: "-1.28e-2",
        corrected: "1.28e-2",
        evidence: "Sign typo in the coded dihedral model: the natural Table 4-15 gives h_Γ·b_Γ = 5·2.56e-3 = \
+1.28e-2, and the coded intercept 0.727 requires the positive natural Γ term (−Γ would give 0.701).",
    },
    Erratum {
        id: "E4.5",
        entry: "eq_4_11",
        item: "x_np_swept_m",
        printed: "0.0610",
        corrected: "0.0609",
        evidence: "Rounding: the equation's own numbers give 0.0402/0.660 = 0.06091 m.",
    },
    Erratum {
        id: "E4.6",
        entry: "eq_4_12",
        item: "delta_x_np_m",
        printed: "0.0145",
        corrected: "0.0144",
        evidence: "Inherits E4.5: 0.06091 − 0.04652 = 0.01439 m, so the prose's \"1.5 cm\" is 1.4 cm.",
    },
    Erratum {
        id: "E4.6b",
        entry: "eq_4_12",
        item: "delta_x_np_prose_cm",
        printed: "1.5",
        corrected: "1.4",
        evidence: "The prose rounds the printed 0.0145 m; the unrounded shift is 0.01439 m = 1.4 cm (E4.6).",
    },
    Erratum {
        id: "E4.7",
        entry: "prose_4_geometry",
        item: "aspect_ratio",
        printed: "0.8",
        corrected: "3.2",
        evidence: "0.8 m is the span: b²/S = 0.8²/0.2 = 3.2. The measured Lα = 0.531 N/deg at q·S = 8.44 N \
is CLα = 3.61 /rad, close to the Helmbold estimate for AR = 3.2 (3.48 /rad), not for AR = 0.8.",
    },
    Erratum {
        id: "E4.8",
        entry: "prose_4_percentages",
        item: "lift_alpha_turbulence_swept_pct",
        printed: "2.8",
        corrected: "2.9",
        evidence: "From the printed means of Table 4-7, (0.679 − 0.660)/0.660 = 2.88 %, which rounds to 2.9 %.",
    },
    Erratum {
        id: "E4.9",
        entry: "prose_4_percentages",
        item: "mx_beta_turbulence_unswept_pct",
        printed: "32",
        corrected: "33",
        evidence: "From the printed means of Table 4-10, (0.0432 − 0.0326)/0.0326 = 32.5 %, i.e. 33 %.",
    },
];

/// Errata of Case (1967): the report's two internal inconsistencies (the
/// Aircraft 1 Dutch-roll damping against its own printed quartic, and the
/// p̂_g level of Table IV against its own printed filter) and a slip in a
/// Table IV voltage.
pub const CASE_1967: &[Erratum] = &[
    Erratum {
        id: "EC.1",
        entry: "case1967_prose_lateral_roots",
        item: "a1_dutch_roll_real",
        printed: "-0.00815",
        corrected: "-0.0095",
        evidence: "The report's own printed quartic (10k1)⁴ + 3.35(10k1)³ + 2.84(10k1)² + 7.01(10k1) + 0.0513 = 0 \
has the roots −0.00073, −0.3153 and −0.00949 ± 0.1486i, not −0.00815 ± 0.148i; Table I gives −0.00959 ± 0.1486i. \
No single Table I digit change gives −0.00815, while replacing the quartic's 2.84 by 2.74 reproduces every printed \
root (−0.318, −0.00813 ± 0.148i, −0.00073): a slip in the root extraction, not in the data.",
    },
    Erratum {
        id: "EC.1a",
        entry: "case1967_table_2",
        item: "dutch_roll, t_half: aircraft_1_asec",
        printed: "84.8",
        corrected: "73.0",
        evidence: "Follows the printed root −0.00815 (ln 2/0.00815 = 85.0 asec) that the printed quartic contradicts \
(EC.1); the quartic's −0.00949 gives ln 2/0.00949 = 73.0 asec.",
    },
    Erratum {
        id: "EC.1b",
        entry: "case1967_table_2",
        item: "dutch_roll, t_half: aircraft_1_s",
        printed: "22.2",
        corrected: "19.1",
        evidence: "EC.1a in seconds: 73.0 asec × t* (0.262 s) = 19.1 s.",
    },
    Erratum {
        id: "EC.2",
        entry: "case1967_table_4",
        item: "sigma_p_g: aircraft_1",
        printed: "0.100",
        corrected: "0.036",
        evidence: "The printed filter F_y, calibrated (Appendix C) to σ_pg = 6.94 k0σ̂, gives 6.94 × 0.130 × 0.04 = 0.0361; \
the printed 0.100 is 6.94 × √k0m × σ̂ = 6.94 × 0.361 × 0.04, with √k0m printed in the same table. Which level the \
analog computer ran is not recoverable (factor 2.8), so case1967_runs simulates both (`pg_levels`).",
    },
    Erratum {
        id: "EC.2a",
        entry: "case1967_table_4",
        item: "sigma_p_g: aircraft_2",
        printed: "0.076",
        corrected: "0.0208",
        evidence: "As EC.2: 6.94 × 0.075 × 0.04 = 0.0208 from the filter; the printed 0.076 is 6.94 × 0.274 × 0.04 (factor 3.7).",
    },
    Erratum {
        id: "EC.2b",
        entry: "case1967_table_4",
        item: "[100 sigma_p_g] volts: aircraft_1",
        printed: "10.0",
        corrected: "3.61",
        evidence: "The voltage is 100 × σ_pg, so it inherits EC.2: 100 × 0.0361 = 3.61 V.",
    },
    Erratum {
        id: "EC.2c",
        entry: "case1967_table_4",
        item: "[100 sigma_p_g] volts: aircraft_2",
        printed: "7.60",
        corrected: "2.08",
        evidence: "The voltage is 100 × σ_pg, so it inherits EC.2a: 100 × 0.0208 = 2.08 V.",
    },
    Erratum {
        id: "EC.3",
        entry: "case1967_table_4",
        item: "[100 sigma_alpha_g_dot] volts: aircraft_2",
        printed: "3.60",
        corrected: "3.66",
        evidence: "The voltage is 100 × σ_α̇g, and the same column prints σ_α̇g = 0.0366 (= 12.2 × 0.075 × 0.04).",
    },
];

/// The evidence shared by the four sign errata of L_r and N_p.
const LATERAL_SIGN_EVIDENCE: &str = "Sign error of L_r = A(p,r) and N_p = A(r,p), printed identically in \
Eq 8-1 and Eq 8-2. (1) The Eq 8-9 gains: a free least-squares fit of all six p- and r-column entries to the \
printed lateral gains moves exactly these two, to −1.000× their printed values, and leaves the rest unchanged; \
with the flip the CARE on Eq 8-2 at I = 0 reproduces 28 of 30 printed gains to four figures, without it the \
maximum relative gain error is 87. (2) Physics: the printed lateral block has eigenvalues {2.90, 0.507, 0, \
−14.25 ± 7.47j} (unstable, no Dutch roll); the flipped one {−20.83 roll, −1.96 ± 8.31j Dutch roll, −0.347 \
spiral, 0 heading}, with L_r > 0 and N_p < 0 as for any conventional aircraft (ch8_lateral_modes). (3) The PC \
closed loop of Eq 8-10 with the printed gains has max Re λ = +1.87 with the printed signs and −0.190 with the \
flip, so the printed Eq 8-2 cannot be the model that was simulated (ch8_lqr_design).";

/// Errata of Chapter 8 (Eq 8-1, Eq 8-2, Eq 8-9).
pub const CHAPTER_8: &[Erratum] = &[
    Erratum {
        id: "E8.1",
        entry: "eq_8_1",
        item: "A(p,r)",
        printed: "-15.27",
        corrected: "15.27",
        evidence: LATERAL_SIGN_EVIDENCE,
    },
    Erratum {
        id: "E8.2",
        entry: "eq_8_1",
        item: "A(r,p)",
        printed: "2.402",
        corrected: "-2.402",
        evidence: LATERAL_SIGN_EVIDENCE,
    },
    Erratum {
        id: "E8.3",
        entry: "eq_8_2",
        item: "A0(p,r)",
        printed: "-15.27",
        corrected: "15.27",
        evidence: LATERAL_SIGN_EVIDENCE,
    },
    Erratum {
        id: "E8.4",
        entry: "eq_8_2",
        item: "A0(r,p)",
        printed: "2.402",
        corrected: "-2.402",
        evidence: LATERAL_SIGN_EVIDENCE,
    },
    Erratum {
        id: "E8.5",
        entry: "eq_8_9",
        item: "K(1,u)",
        printed: "-0.1181",
        corrected: "-0.1810",
        evidence: "Digit error (transposition −0.1810 → −0.1181). The CARE on the model that reproduces the \
other 29 gains to four figures gives −0.18095 (the printed Eq 6-40) or −0.1806 (Eq 6-40 regenerated by the \
Chapter 4–6 chain). No single change to a longitudinal A or B entry, or to Q(u,u), moves K(1,u) alone: every \
such change also moves K(1,w), K(1,q) and K(1,θ), which already match to four figures.",
    },
    Erratum {
        id: "E8.6",
        entry: "eq_8_9",
        item: "design model",
        printed: "Eq 8-1",
        corrected: "Eq 8-2 at I = 0",
        evidence: "Section 8.2 says the controller was designed on Eq 8-1, but Eq 8-1's AVL longitudinal block \
gives K(1,·) = [−0.1933, −0.3903, 0.3995, 5.402] (maximum relative error 0.64 over the gains); Eq 8-2 at its \
mean I = 0 (Eq 6-40 at 3.5 % with B(3,1) = 3.798) reproduces them.",
    },
];

/// Errata of Chapter 5 (the polynomial chaos formulas). Both are symbolic: no
/// printed number depends on them, so the items are the formulas themselves;
/// the Chapter 5 and 6 assessments that rely on the corrected forms cite them.
pub const CHAPTER_5: &[Erratum] = &[
    Erratum {
        id: "E5.1",
        entry: "eq_5_17",
        item: "Galerkin denominator",
        printed: "⟨(Δ)²⟩",
        corrected: "⟨φ_k²⟩",
        evidence: "Galerkin projection onto φ_k divides by the norm of the test function φ_k, not by the \
second moment of the random parameter. For probabilists' Hermite polynomials the two coincide for k ≤ 1 \
(⟨ξ²⟩ = ⟨φ_0²⟩ = ⟨φ_1²⟩ = 1), so for a model linear in the intensity the printed form is harmless; with \
physicists' Hermite polynomials (⟨Δ²⟩ = 1/2) it doubles every expanded eigenvalue, which Fig 6-13 \
(expanded eigenvalues on top of the parametric loci) rules out.",
    },
    Erratum {
        id: "E5.2",
        entry: "eq_5_26",
        item: "variance of a state",
        printed: "E[x²] = Σ x_i²",
        corrected: "Var x = Σ_{k≥1} x_k²⟨φ_k²⟩",
        evidence: "Σ x_i² is the second moment only for an orthonormal basis. With the monic Hermite basis \
He_k that Chapter 5 writes down, ⟨He_k²⟩ = k!, and the printed rule misstates single 3σ values by up to \
30 % (the θ bound of the Eq 6-41 example at 10 s) while changing the plotted envelopes by ≤ 0.5 %. The \
Section 6.5.5 statement that the variance of θ is the sum of the squares of states 20–24 inherits the slip.",
    },
];

/// Errata of Chapter 6 (the parametric model equations).
pub const CHAPTER_6: &[Erratum] = &[Erratum {
    id: "E6.1",
    entry: "eq_6_40",
    item: "B(3,1)",
    printed: "13.7980",
    corrected: "3.798",
    evidence: "Spurious leading digit. The elevator column does not depend on the intensity, so \
linearizing Eq 6-38 cannot change it: Eq 6-36 prints 3.798, Eq 6-38 prints 3.7980 and the longitudinal \
block of Eq 8-2, otherwise identical digit for digit to Eq 6-40, prints 3.798. The Eq 8-9 LQR gains are \
reproduced to four figures with 3.798 (and the Chapter 8 lateral sign fix) and miss by up to 350 % with \
13.798.",
}];

/// Every erratum of both publications, in report order. A chapter's assessor
/// module that finds errata declares them as a `pub const` slice here, chained
/// in this list.
pub fn all() -> impl Iterator<Item = &'static Erratum> {
    CHAPTER_4
        .iter()
        .chain(CHAPTER_5)
        .chain(CHAPTER_6)
        .chain(CHAPTER_8)
        .chain(CASE_1967)
}
