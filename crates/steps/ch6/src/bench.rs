//! `mavpc bench` case for the Chapter 6 model: the compute time of
//! `avl_scaling`, `linearize` and `modal_parametric` with their default
//! parameters (the 0–10 % sweep at 0.01 %, both models, the split search),
//! measured on the steps themselves with in-memory inputs (no engine, no
//! rendering), against the target of 0.5 s for the three together.

use crate::avl_scaling::{self, AvlRatioScaling};
use crate::linearize::{self, Linearize};
use crate::modal_parametric::ModalParametric;
use mavpc_aero::tunnel::DynamicFamily;
use mavpc_engine::bench::{median_seconds, BenchCase, Measurement};
use mavpc_engine::{Step, StepRun};
use mavpc_steps_ch4::dynamic_regression::{self, DynamicRegression, DynamicRegressionParams};
use std::path::Path;

pub const CASE: BenchCase = BenchCase {
    name: "ch6 parametric model",
    run,
};

const REPEAT: usize = 5;

/// The median compute time of step `S` with default parameters on `inputs`.
fn median_run<S: Step>(inputs: &StepRun) -> anyhow::Result<f64> {
    median_seconds(REPEAT, || inputs.run::<S>(&Default::default()).map(drop))
}

fn run(root: &Path) -> anyhow::Result<Vec<Measurement>> {
    let sweep_params = DynamicRegressionParams {
        family: DynamicFamily::Sweep,
        ..Default::default()
    };
    let regression = StepRun::new()
        .file("data", root, "data/tunnel/dynamic_reef_sweep.csv")?
        .run::<DynamicRegression>(&sweep_params)?;
    let scaling_inputs = StepRun::new()
        .output(
            "regression",
            &regression,
            "dynamic_sweep",
            dynamic_regression::MODEL.name(),
        )?
        .file("avl", root, "data/avl/genmav.yaml")?;
    let scaling = scaling_inputs.run::<AvlRatioScaling>(&Default::default())?;
    let linear_inputs =
        StepRun::new().output("model", &scaling, "avl_scaling", avl_scaling::MODEL.name())?;
    let linear = linear_inputs.run::<Linearize>(&Default::default())?;
    let modal_inputs = StepRun::new()
        .output(
            "quadratic",
            &scaling,
            "avl_scaling",
            avl_scaling::MODEL.name(),
        )?
        .output("linear", &linear, "linearize", linearize::MODEL.name())?;
    let t_scaling = median_run::<AvlRatioScaling>(&scaling_inputs)?;
    let t_linear = median_run::<Linearize>(&linear_inputs)?;
    let t_modal = median_run::<ModalParametric>(&modal_inputs)?;
    Ok(vec![
        Measurement::info("`avl_scaling` compute (median)", t_scaling * 1e3, "ms"),
        Measurement::info("`linearize` compute (median)", t_linear * 1e3, "ms"),
        Measurement::info(
            "`modal_parametric` compute, 0–10 % at 0.01 %, both models (median)",
            t_modal * 1e3,
            "ms",
        ),
        Measurement::at_most(
            "the three Chapter 6 model steps together",
            t_scaling + t_linear + t_modal,
            "s",
            0.5,
        ),
    ])
}
