//! `hypotf` for the browser build.
//!
//! Rust's `f32::hypot` calls the C symbol `hypotf`. On wasm32-unknown-unknown that comes from
//! compiler-builtins' port of musl's libm, whose square root runs in software there. egui's
//! tessellator calls it for every outline point it feathers (`Vec2::normalized`), and in the
//! page's CPU profile of the full layout `hypotf` alone took 1.4 ms a frame, two thirds of the
//! tessellation. This definition takes the symbol's place and uses wasm's own `f64.sqrt`.

/// √(x² + y²). In f64 the squares of two f32 are exact and their sum cannot overflow, so the
/// result is the correctly rounded one but for a rare double rounding in the last f32 bit.
/// An infinite side gives +∞ even beside a NaN, as C's `hypotf` does.
#[unsafe(no_mangle)]
pub extern "C" fn hypotf(x: f32, y: f32) -> f32 {
    if x.is_infinite() || y.is_infinite() {
        return f32::INFINITY;
    }
    let (x, y) = (f64::from(x), f64::from(y));
    (x * x + y * y).sqrt() as f32
}
