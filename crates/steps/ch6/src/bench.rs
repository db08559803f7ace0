//! `mavpc bench` case for the Chapter 6 model: the compute time of
//! `avl_scaling`, `linearize` and `modal_parametric` with their default
//! parameters (the 0–10 % sweep at 0.01 %, both models, the split search),
//! measured on the steps themselves with in-memory inputs (no engine, no
//! rendering), against the target of 0.5 s for the three together.

use super::avl_scaling::AvlRatioScaling;
use super::linearize::Linearize;
use super::modal_parametric::ModalParametric;
use mavpc_aero::tunnel::DynamicFamily;
use mavpc_engine::bench::{median_seconds, BenchCase, Measurement};
use mavpc_engine::StepRun;
use mavpc_steps_ch4::dynamic_regression::{DynamicRegression, DynamicRegressionParams};
use std::path::Path;

pub const CASE: BenchCase = BenchCase {
    name: "ch6 parametric model",
    run,
};

const REPEAT: usize = 5;

fn run(root: &Path) -> anyhow::Result<Vec<Measurement>> {
    let sweep_params = DynamicRegressionParams {
        family: DynamicFamily::Sweep,
        ..Default::default()
    };
    let regression = StepRun::new()
        .file("data", root, "data/tunnel/dynamic_reef_sweep.csv")?
        .run::<DynamicRegression>(&sweep_params)?;
    let scaling_inputs = StepRun::new()
        .output("regression", &regression, "dynamic_sweep", "model")?
        .file("avl", root, "data/avl/genmav.yaml")?;
    let scaling = scaling_inputs.run::<AvlRatioScaling>(&Default::default())?;
    let linear_inputs = StepRun::new().output("model", &scaling, "avl_scaling", "model")?;
    let linear = linear_inputs.run::<Linearize>(&Default::default())?;
    let modal_inputs = StepRun::new()
        .output("quadratic", &scaling, "avl_scaling", "model")?
        .output("linear", &linear, "linearize", "model")?;
    let t_scaling = median_seconds(REPEAT, || {
        scaling_inputs
            .run::<AvlRatioScaling>(&Default::default())
            .map(drop)
    })?;
    let t_linear = median_seconds(REPEAT, || {
        linear_inputs
            .run::<Linearize>(&Default::default())
            .map(drop)
    })?;
    let t_modal = median_seconds(REPEAT, || {
        modal_inputs
            .run::<ModalParametric>(&Default::default())
            .map(drop)
    })?;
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
