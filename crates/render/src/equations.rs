//! Matrix equations as they are published: the JSON form
//! (`results/models/eq_<ch>_<n>.json`) and the LaTeX form the dissertation
//! prints, of a (parametric) state-space model.

use mavpc_numerics::linsys::{serde_matrix, Matrix, ParametricStateSpace, Signal};

/// The published form of matrix equations (`results/models/eq_<ch>_<n>.json`):
/// one object with `states` and `inputs` (names), each matrix under its symbol
/// as an array of rows, and `units` (state and input units) and `notes`.
pub fn matrix_json(
    states: &[Signal],
    inputs: &[Signal],
    matrices: &[(&str, &Matrix)],
    notes: &[String],
) -> serde_json::Value {
    let names = |s: &[Signal]| s.iter().map(|x| x.name.clone()).collect::<Vec<_>>();
    let mut object = serde_json::Map::new();
    object.insert("states".into(), serde_json::json!(names(states)));
    object.insert("inputs".into(), serde_json::json!(names(inputs)));
    for (symbol, m) in matrices {
        object.insert(
            (*symbol).to_owned(),
            serde_json::json!(serde_matrix::to_rows(m)),
        );
    }
    let units: serde_json::Map<String, serde_json::Value> = states
        .iter()
        .chain(inputs)
        .map(|s| (s.name.clone(), serde_json::Value::String(s.unit.clone())))
        .collect();
    object.insert("units".into(), serde_json::Value::Object(units));
    object.insert("notes".into(), serde_json::json!(notes));
    serde_json::Value::Object(object)
}

/// `matrix_json` of a parametric model: `A0, A1, …` for the coefficients of
/// A(p) and `B` (or `B0, B1, …` if B depends on p).
pub fn parametric_json(model: &ParametricStateSpace, notes: &[String]) -> serde_json::Value {
    let a_names: Vec<String> = (0..model.a.len()).map(|k| format!("A{k}")).collect();
    let b_names: Vec<String> = if model.b.len() == 1 {
        vec!["B".into()]
    } else {
        (0..model.b.len()).map(|k| format!("B{k}")).collect()
    };
    let matrices: Vec<(&str, &Matrix)> = a_names
        .iter()
        .map(String::as_str)
        .zip(&model.a)
        .chain(b_names.iter().map(String::as_str).zip(&model.b))
        .collect();
    let mut value = matrix_json(&model.states, &model.inputs, &matrices, notes);
    value["parameter"] = serde_json::json!({
        "name": model.parameter.name,
        "unit": model.parameter.unit,
        "reference": model.parameter_reference,
    });
    value
}

/// LaTeX (amsmath) rendering of a parametric model as the dissertation prints
/// it: one equation ẋ = A(p)·x + B(p)·u with every entry written as a
/// polynomial in `parameter_symbol` (e.g. `I`, `\tilde{I}`), numbers to
/// `significant` figures. `comments` become `%` lines above the equation.
pub fn parametric_latex(
    model: &ParametricStateSpace,
    parameter_symbol: &str,
    significant: u8,
    comments: &[String],
) -> String {
    let column = |symbols: Vec<String>| {
        format!(
            "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
            symbols.join(" \\\\ ")
        )
    };
    let matrix = |coefficients: &[Matrix]| {
        let (rows, cols) = coefficients[0].shape();
        let body: Vec<String> = (0..rows)
            .map(|i| {
                (0..cols)
                    .map(|j| {
                        let c: Vec<f64> = coefficients.iter().map(|m| m[(i, j)]).collect();
                        latex_polynomial(&c, parameter_symbol, significant)
                    })
                    .collect::<Vec<_>>()
                    .join(" & ")
            })
            .collect();
        format!(
            "\\begin{{bmatrix}}\n  {}\n\\end{{bmatrix}}",
            body.join(" \\\\\n  ")
        )
    };
    let symbols = |s: &[Signal], dotted: bool| {
        s.iter()
            .map(|x| {
                let sym = latex_symbol(&x.name);
                if dotted {
                    format!("\\dot{{{sym}}}")
                } else {
                    sym
                }
            })
            .collect::<Vec<_>>()
    };
    let mut out: String = comments
        .iter()
        .map(|c| format!("% {}\n", c.replace('\n', " ")))
        .collect();
    out.push_str("\\begin{equation}\n");
    out.push_str(&column(symbols(&model.states, true)));
    out.push_str("\n=\n");
    out.push_str(&matrix(&model.a));
    out.push('\n');
    out.push_str(&column(symbols(&model.states, false)));
    if !model.inputs.is_empty() {
        out.push_str("\n+\n");
        out.push_str(&matrix(&model.b));
        out.push('\n');
        let inputs = symbols(&model.inputs, false);
        if inputs.len() == 1 {
            out.push_str(&inputs[0]);
        } else {
            out.push_str(&column(inputs));
        }
    }
    out.push_str("\n\\end{equation}\n");
    out
}

/// c0 + c1·p + c2·p² + … with zero terms left out ("0" if all vanish).
fn latex_polynomial(coefficients: &[f64], symbol: &str, significant: u8) -> String {
    let mut out = String::new();
    for (k, &c) in coefficients.iter().enumerate() {
        if c == 0.0 {
            continue;
        }
        let magnitude = latex_number(c.abs(), significant);
        let power = match k {
            0 => String::new(),
            1 => format!("\\,{symbol}"),
            _ => format!("\\,{symbol}^{{{k}}}"),
        };
        let sign = if c < 0.0 { "-" } else { "+" };
        if out.is_empty() {
            out = format!("{}{magnitude}{power}", if c < 0.0 { "-" } else { "" });
        } else {
            out.push_str(&format!(" {sign} {magnitude}{power}"));
        }
    }
    if out.is_empty() {
        "0".into()
    } else {
        out
    }
}

/// A number at `significant` figures, scientific notation as `a \times 10^{b}`.
fn latex_number(x: f64, significant: u8) -> String {
    let text = crate::tables::format_significant(x, significant);
    match text.split_once('e') {
        Some((mantissa, exponent)) => format!("{mantissa} \\times 10^{{{exponent}}}"),
        None => text,
    }
}

/// `theta` → `\theta`, `delta_e` → `\delta_{e}`, `u` → `u`.
fn latex_symbol(name: &str) -> String {
    const GREEK: [&str; 10] = [
        "alpha", "beta", "gamma", "delta", "theta", "phi", "psi", "xi", "eta", "sigma",
    ];
    let (base, sub) = name.split_once('_').unwrap_or((name, ""));
    let base = if GREEK.contains(&base) {
        format!("\\{base}")
    } else {
        base.to_owned()
    };
    if sub.is_empty() {
        base
    } else {
        format!("{base}_{{{sub}}}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn published_form_has_names_and_rows() {
        let model = ParametricStateSpace {
            states: vec![Signal::new("u", "m/s"), Signal::new("w", "m/s")],
            inputs: vec![Signal::new("delta_e", "rad")],
            parameter: Signal::new("turbulence_intensity_deviation", "%"),
            parameter_reference: 3.5,
            a: vec![
                Matrix::identity(2, 2),
                Matrix::from_row_slice(2, 2, &[0.0, 1.0, 2.0, 3.0]),
            ],
            b: vec![Matrix::from_row_slice(2, 1, &[0.5, -1.0])],
        };
        let v = parametric_json(&model, &["note".into()]);
        assert_eq!(v["states"], serde_json::json!(["u", "w"]));
        assert_eq!(v["A1"], serde_json::json!([[0.0, 1.0], [2.0, 3.0]]));
        assert_eq!(v["B"], serde_json::json!([[0.5], [-1.0]]));
        assert_eq!(v["units"]["delta_e"], "rad");
        assert_eq!(v["parameter"]["reference"], 3.5);
    }

    #[test]
    fn latex_writes_polynomial_entries() {
        let model = ParametricStateSpace {
            states: vec![Signal::new("u", "m/s"), Signal::new("theta", "rad")],
            inputs: vec![Signal::new("delta_e", "rad")],
            parameter: Signal::new("turbulence_intensity", "%"),
            parameter_reference: 0.0,
            a: vec![
                Matrix::from_row_slice(2, 2, &[-0.0232, -9.81, 0.0, 0.0]),
                Matrix::from_row_slice(2, 2, &[-0.006086, 0.0, 0.0, 0.0]),
                Matrix::from_row_slice(2, 2, &[0.000345, 0.0, 0.0, 0.0]),
            ],
            b: vec![Matrix::from_column_slice(2, 1, &[3.798, 0.0])],
        };
        let tex = parametric_latex(&model, "I", 4, &["Eq 6-38".into()]);
        assert!(tex.starts_with("% Eq 6-38\n\\begin{equation}"), "{tex}");
        assert!(
            tex.contains("-0.02320 - 0.006086\\,I + 3.450 \\times 10^{-4}\\,I^{2} & -9.810"),
            "{tex}"
        );
        assert!(
            tex.contains("\\dot{\\theta}") && tex.contains("\n\\delta_{e}\n"),
            "{tex}"
        );
    }
}
