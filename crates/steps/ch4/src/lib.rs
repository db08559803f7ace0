//! Chapter 4 (wind-tunnel testing): the steps `static_tunnel` (RMIT static
//! tests, Tables 4-1…4-11, Figs 4-3…4-7, Eq 4-9…4-14) and `dynamic_regression`
//! (REEF dynamic tests, stepwise quadratic regression, Tables 4-12…4-16,
//! Figs 4-10/4-11), the tunnel CSV schemas they read, and their report
//! assessments.

mod assess;
pub mod check_data;
pub mod dynamic_regression;
pub mod static_tunnel;
pub mod tunnel_data;

pub use assess::assess;
pub use dynamic_regression::{DynamicRegression, FittedFamily};
pub use static_tunnel::StaticTunnel;

/// Registers this chapter's step kinds.
pub fn register(registry: &mut mavpc_engine::Registry) {
    registry
        .register::<StaticTunnel>()
        .register::<DynamicRegression>();
}
