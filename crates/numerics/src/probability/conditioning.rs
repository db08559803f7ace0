//! Algorithm 7.2's inner steps at one POI: the probability that g(x) lies in
//! its bounds, and the moments of every variable under the truncated and
//! renormalized joint pdf ("Normalize segments of joint pdfs where g(x) lies
//! within given bounds", Figs 7-12 and 8-5), ready for Eq 7-20.
//!
//! For each crossing-time component the latent variables constrained by the
//! region (1 or 2 of them) are truncated; every other latent variable is
//! z_j = c_j + β_jᵀ z_s + ε_j with ε_j Gaussian and independent of z_s
//! (Pearson–Lee selection), so its moments follow exactly from the truncated
//! moments of z_s: exact in 1-D, the 2-D rule of `normal` in 2-D. Physical
//! values are polynomials h_j of the latent ones (degree 1 for the Gaussian
//! reconstruction), so every moment is a finite sum over that table.

use super::crossing::{Component, PoiDistribution};
use super::normal::{
    binomial, bivariate_box_moments, centred_normal_moment, normal_interval_moments,
};
use super::reconstruction::ReconstructedState;
use super::ProbabilityError;
use crate::linsys::{serde_matrix, Matrix};
use serde::{Deserialize, Serialize};

/// Bounds on one variable (either may be infinite).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bound {
    pub variable: String,
    pub lo: f64,
    pub hi: f64,
}

/// A union of disjoint boxes, each bounding the same one or two variables
/// (y for collision zones, (y, φ) for sensing targets).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Region {
    pub boxes: Vec<Vec<Bound>>,
}

impl Region {
    /// One box.
    pub fn single(bounds: Vec<Bound>) -> Self {
        Self {
            boxes: vec![bounds],
        }
    }

    /// The complement of a one-box region as disjoint boxes: for bounds on
    /// (v1, v2): {v1 < lo1}, {v1 > hi1}, {v1 in, v2 < lo2}, {v1 in, v2 > hi2}.
    pub fn complement(&self) -> Result<Self, ProbabilityError> {
        let [single] = self.boxes.as_slice() else {
            return Err(ProbabilityError::Region(
                "complement of a multi-box region".into(),
            ));
        };
        let mut boxes = Vec::new();
        for (k, b) in single.iter().enumerate() {
            for (lo, hi) in [(f64::NEG_INFINITY, b.lo), (b.hi, f64::INFINITY)] {
                let mut piece: Vec<Bound> = single[..k].to_vec();
                piece.push(Bound {
                    variable: b.variable.clone(),
                    lo,
                    hi,
                });
                piece.extend(single[k + 1..].iter().map(|o| Bound {
                    variable: o.variable.clone(),
                    lo: f64::NEG_INFINITY,
                    hi: f64::INFINITY,
                }));
                boxes.push(piece);
            }
        }
        Ok(Self { boxes })
    }

    /// Whether `value(variable)` lies in the region.
    pub fn contains(&self, value: impl Fn(&str) -> f64) -> bool {
        self.boxes.iter().any(|b| {
            b.iter()
                .all(|bd| (bd.lo..=bd.hi).contains(&value(&bd.variable)))
        })
    }
}

/// Moments of the state conditioned on x = x_POI and on the region: the
/// "conditional initial conditions" Algorithm 7.2 hands to the re-simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConditionedState {
    pub x_poi_m: f64,
    /// P(region | x = x_POI).
    pub probability: f64,
    /// E[t_c | region]: the time the re-simulation starts at.
    pub restart_time_s: f64,
    /// Standard deviation of t_c given the region (the restart ignores it).
    pub restart_time_sd_s: f64,
    pub variables: Vec<String>,
    pub mean: Vec<f64>,
    #[serde(with = "serde_matrix")]
    pub covariance: Matrix,
    /// Central moments μ_2..μ_K of each variable (`central_moments[j][0]` = variance).
    pub central_moments: Vec<Vec<f64>>,
}

/// A box resolved to variable indices.
struct ResolvedBox {
    bounds: Vec<(usize, f64, f64)>,
}

impl PoiDistribution {
    fn resolve(
        &self,
        region: &Region,
        variables: &[String],
    ) -> Result<Vec<ResolvedBox>, ProbabilityError> {
        let mut names: Option<Vec<&str>> = None;
        region
            .boxes
            .iter()
            .map(|b| {
                let these: Vec<&str> = b.iter().map(|bd| bd.variable.as_str()).collect();
                if these.is_empty() || these.len() > 2 {
                    return Err(ProbabilityError::Region(format!(
                        "a box bounds {} variables: expected 1 or 2",
                        these.len()
                    )));
                }
                match &names {
                    Some(n) if *n != these => {
                        return Err(ProbabilityError::Region(
                            "boxes bound different variables".into(),
                        ))
                    }
                    _ => names = Some(these),
                }
                let bounds = b
                    .iter()
                    .map(|bd| {
                        let j = variables
                            .iter()
                            .position(|v| *v == bd.variable)
                            .ok_or_else(|| {
                                ProbabilityError::UnknownVariable(bd.variable.clone())
                            })?;
                        if j == self.x_index {
                            return Err(ProbabilityError::Region(
                                "a region may not bound the crossing variable".into(),
                            ));
                        }
                        if bd.lo.is_nan() || bd.hi.is_nan() || bd.lo > bd.hi {
                            return Err(ProbabilityError::Region(format!(
                                "{}: lower bound {} above upper bound {}",
                                bd.variable, bd.lo, bd.hi
                            )));
                        }
                        Ok((j, bd.lo, bd.hi))
                    })
                    .collect::<Result<_, _>>()?;
                Ok(ResolvedBox { bounds })
            })
            .collect()
    }

    /// P(region | x = x_POI), e.g. P(NF1) of Eq 7-17 or P(S1) of Section 8.4.
    pub fn region_probability(
        &self,
        region: &Region,
        variables: &[String],
    ) -> Result<f64, ProbabilityError> {
        let boxes = self.resolve(region, variables)?;
        Ok(self
            .components
            .iter()
            .map(|c| {
                let s = &self.states[c.time_index];
                c.weight
                    * boxes
                        .iter()
                        .map(|b| truncation(s, c, b, 0).table[0][0])
                        .sum::<f64>()
            })
            .sum())
    }

    /// Probability of the region and the moments (to order `n_moments` ≥ 2) of
    /// all variables given x = x_POI and the region.
    pub fn condition(
        &self,
        region: &Region,
        variables: &[String],
        n_moments: usize,
        min_probability: f64,
    ) -> Result<ConditionedState, ProbabilityError> {
        let boxes = self.resolve(region, variables)?;
        let n = variables.len();
        let k_max = n_moments.max(2);
        let sums = self.region_sums(&boxes, n, k_max);
        let probability = sums.probability;
        if probability.is_nan() || probability <= min_probability {
            return Err(ProbabilityError::NegligibleEvent { probability });
        }
        let standardized: Vec<Vec<f64>> = sums
            .marginal
            .iter()
            .map(|m| m.iter().map(|v| v / probability).collect())
            .collect();
        let (center, scale) = (&sums.center, &sums.scale);
        let mean: Vec<f64> = (0..n)
            .map(|j| center[j] + scale[j] * standardized[j][1])
            .collect();
        let central_moments: Vec<Vec<f64>> = (0..n)
            .map(|j| physical_central_moments(&standardized[j], scale[j], k_max))
            .collect();
        let mut covariance = Matrix::zeros(n, n);
        for j in 0..n {
            covariance[(j, j)] = central_moments[j][0];
            for l in (j + 1)..n {
                let e = sums.cross[(j, l)] / probability;
                let v = scale[j] * scale[l] * (e - standardized[j][1] * standardized[l][1]);
                covariance[(j, l)] = v;
                covariance[(l, j)] = v;
            }
        }
        let t_mean = sums.time_moments[0] / probability;
        Ok(ConditionedState {
            x_poi_m: self.crossing.x_poi_m,
            probability,
            restart_time_s: t_mean,
            restart_time_sd_s: (sums.time_moments[1] / probability - t_mean * t_mean)
                .max(0.0)
                .sqrt(),
            variables: variables.to_vec(),
            mean,
            covariance,
            central_moments,
        })
    }

    /// The unnormalized moment sums over the components and `boxes` of the n
    /// variables, each standardized by its reference scale, to order `k_max`.
    fn region_sums(&self, boxes: &[ResolvedBox], n: usize, k_max: usize) -> RegionSums {
        let degrees: Vec<usize> = (0..n)
            .map(|j| {
                self.components
                    .iter()
                    .map(|c| transform_degree(&self.states[c.time_index], j))
                    .max()
                    .unwrap_or(1)
            })
            .collect();
        let max_degree = degrees.iter().copied().max().unwrap_or(1);
        let order = max_degree * k_max;
        let (center, scale) = self.reference_scales(n);
        let mut sums = RegionSums {
            probability: 0.0,
            time_moments: [0.0; 2],
            marginal: vec![vec![0.0; k_max + 1]; n],
            cross: Matrix::zeros(n, n),
            center,
            scale,
        };
        for c in &self.components {
            let s = &self.states[c.time_index];
            let polys: Vec<Vec<f64>> = (0..n)
                .map(|j| standardized_polynomial(s, j, sums.center[j], sums.scale[j]))
                .collect();
            for b in boxes {
                let tr = truncation(s, c, b, order);
                if tr.table[0][0] != 0.0 {
                    sums.add(c, s.time_s, &tr, &polys, k_max);
                }
            }
        }
        sums
    }

    /// Mixture mean and standard deviation of each variable's (unconditioned)
    /// marginals over the components: the scale the moments are computed in.
    fn reference_scales(&self, n: usize) -> (Vec<f64>, Vec<f64>) {
        let mut center = vec![0.0; n];
        let mut second = vec![0.0; n];
        for c in &self.components {
            let s = &self.states[c.time_index];
            for j in 0..n {
                center[j] += c.weight * s.mean[j];
                second[j] += c.weight * (s.sd[j] * s.sd[j] + s.mean[j] * s.mean[j]);
            }
        }
        let scale = (0..n)
            .map(|j| {
                let v = (second[j] - center[j] * center[j]).max(0.0).sqrt();
                if v > 1e-12 * (1.0 + center[j].abs()) {
                    v
                } else {
                    1.0
                }
            })
            .collect();
        (center, scale)
    }
}

/// Sums over the components and boxes of a region: its probability, the first
/// two moments of the crossing time, the marginal moments E[x̃_j^k] and the
/// cross moments E[x̃_j x̃_l] (j < l) of the standardized variables
/// x̃ = (x − center)/scale, each weighted by the probability (not yet
/// normalized).
struct RegionSums {
    probability: f64,
    time_moments: [f64; 2],
    /// [variable][k], k = 0..=k_max.
    marginal: Vec<Vec<f64>>,
    cross: Matrix,
    center: Vec<f64>,
    scale: Vec<f64>,
}

impl RegionSums {
    /// Adds one component's truncation `tr` to one box (crossing time `t`);
    /// `polys` are the standardized physical polynomials of the latent variables.
    fn add(&mut self, c: &Component, t: f64, tr: &Truncation, polys: &[Vec<f64>], k_max: usize) {
        let n = polys.len();
        let p = tr.table[0][0];
        self.probability += c.weight * p;
        self.time_moments[0] += c.weight * p * t;
        self.time_moments[1] += c.weight * p * t * t;
        let forms: Vec<LatentForm> = (0..n).map(|j| tr.latent_form(j)).collect();
        for j in 0..n {
            let latent = forms[j].moments(&tr.table, polys[j].len().saturating_sub(1) * k_max);
            let mut power = vec![1.0];
            for (k, acc) in self.marginal[j].iter_mut().enumerate() {
                if k > 0 {
                    power = poly_mul_1d(&power, &polys[j]);
                }
                *acc += c.weight * power.iter().zip(&latent).map(|(a, m)| a * m).sum::<f64>();
            }
        }
        for j in 0..n {
            for l in (j + 1)..n {
                let m = pair_moment(&forms[j], &forms[l], tr, &polys[j], &polys[l]);
                self.cross[(j, l)] += c.weight * m;
            }
        }
    }
}

/// Central moments of orders 2..=k_max of a variable in physical units, from
/// its raw moments `m` (m[k] = E[x̃^k]) of the standardized x̃ = (x − c)/scale.
fn physical_central_moments(m: &[f64], scale: f64, k_max: usize) -> Vec<f64> {
    (2..=k_max)
        .map(|k| {
            let c: f64 = (0..=k)
                .map(|r| binomial(k, r) * m[r] * (-m[1]).powi((k - r) as i32))
                .sum();
            // Round-off can leave an exactly-conditioned variable (x = x_POI)
            // with a variance of −1e-17; variances are clamped at zero.
            let value = c * scale.powi(k as i32);
            if k == 2 {
                value.max(0.0)
            } else {
                value
            }
        })
        .collect()
}

fn transform_degree(s: &ReconstructedState, j: usize) -> usize {
    if s.is_deterministic(j) {
        0
    } else {
        s.transforms[j].len() - 1
    }
}

/// Coefficients (in the latent z_j) of (v_j − center)/scale = (mean_j + σ_j h_j(z) − center)/scale.
fn standardized_polynomial(s: &ReconstructedState, j: usize, center: f64, scale: f64) -> Vec<f64> {
    let offset = (s.mean[j] - center) / scale;
    if s.is_deterministic(j) {
        return vec![offset];
    }
    let mut p: Vec<f64> = s.transforms[j]
        .iter()
        .map(|a| a * s.sd[j] / scale)
        .collect();
    p[0] += offset;
    p
}

/// A component truncated to one box: the latent dimensions z_s it constrains,
/// their conditional Gaussian, and the table E[z_s1^a z_s2^b 1{box}].
struct Truncation<'c> {
    component: &'c Component,
    dims: Vec<usize>,
    /// (S_ss)⁻¹ (pseudo-inverse).
    s_inv: Matrix,
    table: Vec<Vec<f64>>,
}

/// Truncates `c` to box `b`; deterministic bounded variables contribute an indicator.
fn truncation<'c>(
    s: &ReconstructedState,
    c: &'c Component,
    b: &ResolvedBox,
    order: usize,
) -> Truncation<'c> {
    let mut indicator = 1.0;
    let mut dims = Vec::new();
    let mut lo = Vec::new();
    let mut hi = Vec::new();
    for &(j, l, h) in &b.bounds {
        if s.is_deterministic(j) {
            if !(l..=h).contains(&s.mean[j]) {
                indicator = 0.0;
            }
        } else {
            dims.push(j);
            lo.push(s.latent_of(j, l));
            hi.push(s.latent_of(j, h));
        }
    }
    let mut table = vec![vec![0.0; order + 1]; order + 1];
    let m = &c.latent_mean;
    let cv = &c.latent_cov;
    match dims.as_slice() {
        [] => table[0][0] = 1.0,
        [a] => {
            let col =
                normal_interval_moments(m[*a], cv[(*a, *a)].max(0.0).sqrt(), lo[0], hi[0], order);
            for (row, v) in table.iter_mut().zip(col) {
                row[0] = v;
            }
        }
        [a, b] => {
            table = bivariate_box_moments(
                [m[*a], m[*b]],
                [[cv[(*a, *a)], cv[(*a, *b)]], [cv[(*b, *a)], cv[(*b, *b)]]],
                [lo[0], lo[1]],
                [hi[0], hi[1]],
                order,
            );
        }
        _ => unreachable!("boxes bound at most two variables"),
    }
    table.iter_mut().flatten().for_each(|v| *v *= indicator);
    let d = dims.len();
    let s_ss = Matrix::from_fn(d, d, |i, k| cv[(dims[i], dims[k])]);
    let s_inv = s_ss
        .pseudo_inverse(1e-14)
        .unwrap_or_else(|_| Matrix::zeros(d, d));
    Truncation {
        component: c,
        dims,
        s_inv,
        table,
    }
}

/// z_j = c + β·z_s + ε, ε ~ N(0, τ²) independent of z_s.
struct LatentForm {
    c: f64,
    beta: [f64; 2],
    /// Cov(z_j, z_s)·S_ss⁻¹ row, kept to form Cov(ε_j, ε_l).
    s_js: Vec<f64>,
    tau2: f64,
    index: usize,
}

impl Truncation<'_> {
    fn latent_form(&self, j: usize) -> LatentForm {
        let m = &self.component.latent_mean;
        let cv = &self.component.latent_cov;
        let d = self.dims.len();
        let s_js: Vec<f64> = self.dims.iter().map(|&s| cv[(j, s)]).collect();
        let mut beta = [0.0; 2];
        for (i, b) in beta.iter_mut().enumerate().take(d) {
            *b = (0..d).map(|k| s_js[k] * self.s_inv[(k, i)]).sum();
        }
        let c = m[j] - (0..d).map(|i| beta[i] * m[self.dims[i]]).sum::<f64>();
        let explained: f64 = (0..d).map(|i| beta[i] * s_js[i]).sum();
        LatentForm {
            c,
            beta,
            s_js,
            tau2: (cv[(j, j)] - explained).max(0.0),
            index: j,
        }
    }

    /// Cov(ε_j, ε_l) = S_jl − S_js S_ss⁻¹ S_sl.
    fn residual_covariance(&self, a: &LatentForm, b: &LatentForm) -> f64 {
        let d = self.dims.len();
        let mut explained = 0.0;
        for i in 0..d {
            for k in 0..d {
                explained += a.s_js[i] * self.s_inv[(i, k)] * b.s_js[k];
            }
        }
        self.component.latent_cov[(a.index, b.index)] - explained
    }
}

impl LatentForm {
    /// E[z_j^n 1{box}], n = 0..=max_n.
    fn moments(&self, table: &[Vec<f64>], max_n: usize) -> Vec<f64> {
        let lin: Vec<f64> = (0..=max_n)
            .map(|m| expect(&affine_power(self.c, self.beta, m), table))
            .collect();
        let sd = self.tau2.sqrt();
        (0..=max_n)
            .map(|n| {
                (0..=n)
                    .map(|r| binomial(n, r) * centred_normal_moment(sd, r) * lin[n - r])
                    .sum()
            })
            .collect()
    }
}

/// E[u_j u_l 1{box}] for u = polynomial of the latent value.
fn pair_moment(a: &LatentForm, b: &LatentForm, tr: &Truncation, pa: &[f64], pb: &[f64]) -> f64 {
    let kappa = tr.residual_covariance(a, b);
    let mut total = 0.0;
    for (da, ca) in pa.iter().enumerate() {
        for (db, cb) in pb.iter().enumerate() {
            if *ca == 0.0 || *cb == 0.0 {
                continue;
            }
            let mut e = 0.0;
            for p in 0..=da {
                for q in 0..=db {
                    let eps = bivariate_centred_moment(a.tau2, b.tau2, kappa, p, q);
                    if eps == 0.0 {
                        continue;
                    }
                    let lin = poly_mul_2d(
                        &affine_power(a.c, a.beta, da - p),
                        &affine_power(b.c, b.beta, db - q),
                    );
                    e += binomial(da, p) * binomial(db, q) * eps * expect(&lin, &tr.table);
                }
            }
            total += ca * cb * e;
        }
    }
    total
}

/// E[ε1^p ε2^q] for (ε1, ε2) ~ N(0, [[v1, c], [c, v2]]) (Stein's identity).
fn bivariate_centred_moment(v1: f64, v2: f64, c: f64, p: usize, q: usize) -> f64 {
    if p == 0 {
        return centred_normal_moment(v2.max(0.0).sqrt(), q);
    }
    let mut out = 0.0;
    if p >= 2 {
        out += (p - 1) as f64 * v1 * bivariate_centred_moment(v1, v2, c, p - 2, q);
    }
    if q >= 1 {
        out += q as f64 * c * bivariate_centred_moment(v1, v2, c, p - 1, q - 1);
    }
    out
}

/// Coefficients [a][b] of (c + β1 z1 + β2 z2)^m (multinomial).
fn affine_power(c: f64, beta: [f64; 2], m: usize) -> Vec<Vec<f64>> {
    (0..=m)
        .map(|a| {
            (0..=m)
                .map(|b| {
                    if a + b > m {
                        0.0
                    } else {
                        binomial(m, a)
                            * binomial(m - a, b)
                            * beta[0].powi(a as i32)
                            * beta[1].powi(b as i32)
                            * c.powi((m - a - b) as i32)
                    }
                })
                .collect()
        })
        .collect()
}

fn poly_mul_2d(x: &[Vec<f64>], y: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = x.len() + y.len() - 1;
    let mut out = vec![vec![0.0; n]; n];
    for (a1, row1) in x.iter().enumerate() {
        for (b1, v1) in row1.iter().enumerate().filter(|(_, v)| **v != 0.0) {
            for (a2, row2) in y.iter().enumerate() {
                for (b2, v2) in row2.iter().enumerate() {
                    out[a1 + a2][b1 + b2] += v1 * v2;
                }
            }
        }
    }
    out
}

fn poly_mul_1d(x: &[f64], y: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; x.len() + y.len() - 1];
    for (i, a) in x.iter().enumerate() {
        for (k, b) in y.iter().enumerate() {
            out[i + k] += a * b;
        }
    }
    out
}

/// Σ coef[a][b]·table[a][b].
fn expect(coef: &[Vec<f64>], table: &[Vec<f64>]) -> f64 {
    coef.iter()
        .zip(table)
        .map(|(cr, tr)| cr.iter().zip(tr).map(|(c, t)| c * t).sum::<f64>())
        .sum()
}
