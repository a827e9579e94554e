//! Scenario files for headless runs: kinematic ones for `stereoflight integrate` (attitude
//! only, at given body rates) and flight ones for `stereoflight simulate` (an aircraft, its start,
//! a figure or a schedule of control inputs), and the trajectory a flight writes.

pub mod flight;
pub mod kinematic;
pub mod trajectory;

pub use flight::{
    FlightEnd, FlightRun, FlightScenario, FlightScenarioError, FlightSummary, FlyError,
};
pub use kinematic::{
    IntegrationBlewUp, KinematicScenario, MAX_STEPS, NotARotation, ROTATION_TOLERANCE, RateSegment,
    ScenarioError, check_rotation, unit_quaternion,
};
pub use trajectory::{JsonTrajectory, TrajectoryRow, write_csv, write_csv_header, write_csv_row};
