//! The app's egui UI as assistive technology reads it: the AccessKit tree egui builds
//! each frame, which eframe's `accesskit` feature hands to the platform natively (AT-SPI on
//! Linux, UI Automation on Windows, NSAccessibility on macOS). Every button, checkbox, slider and
//! combo box has a name, and the controls a keyboard user needs are there by name.

use eframe::egui;
use egui::accesskit::{Node, NodeId, Role};
use stereoflight::ui::gamepad::DeviceReading;
use stereoflight::ui::headless::HeadlessApp;

/// The nodes of the tree egui sends after a few frames of the app for `query`.
fn tree(query: &str) -> Vec<(NodeId, Node)> {
    let mut app = HeadlessApp::new(query, egui::vec2(1280.0, 1400.0)).0;
    app.ctx.enable_accesskit();
    // The Teach and Controls panels open too, for their sliders: a pad plugged in opens the
    // Controls panel.
    app.bench.teach = true;
    app.bench.controls.gamepads.set_source(Box::new(|| {
        Ok(vec![DeviceReading {
            key: "0".into(),
            name: "Xbox 360 Controller (XInput STANDARD GAMEPAD)".into(),
            mapping: "standard".into(),
            axes: vec![0.0; 4],
            buttons: vec![false; 17],
        }])
    }));
    app.idle(3);
    let output = app.run(vec![]);
    output
        .platform_output
        .accesskit_update
        .expect("egui sends an AccessKit tree once it is enabled")
        .nodes
}

/// A node's accessible name: its label, else the names of the nodes it is labelled by (egui
/// names a slider by its text's label that way), else its value.
fn name(nodes: &[(NodeId, Node)], node: &Node) -> String {
    if let Some(label) = node.label() {
        return label.to_string();
    }
    let by: Vec<String> = node
        .labelled_by()
        .iter()
        .filter_map(|id| nodes.iter().find(|(n, _)| n == id))
        .map(|(_, n)| {
            n.label()
                .or_else(|| n.value())
                .unwrap_or_default()
                .to_string()
        })
        .collect();
    if by.iter().any(|n| !n.trim().is_empty()) {
        return by.join(" ");
    }
    node.value().unwrap_or_default().to_string()
}

const CONTROLS: [Role; 4] = [Role::Button, Role::CheckBox, Role::Slider, Role::ComboBox];

#[test]
fn every_control_has_a_name_and_the_main_ones_are_there() {
    for query in ["", "lesson=hammerhead-switching", "ui=minimal"] {
        let nodes = tree(query);
        let controls: Vec<&Node> = nodes
            .iter()
            .map(|(_, n)| n)
            .filter(|n| CONTROLS.contains(&n.role()))
            .collect();
        assert!(!controls.is_empty(), "{query}: no controls");
        let unnamed: Vec<String> = controls
            .iter()
            .filter(|n| name(&nodes, n).trim().is_empty())
            .map(|n| format!("{:?} {:?}", n.role(), n.bounds()))
            .collect();
        assert!(
            unnamed.is_empty(),
            "{query}: controls without a name: {unnamed:?}"
        );
    }
    let nodes = tree("");
    // Named as controls, not merely as text beside them.
    let names: Vec<String> = nodes
        .iter()
        .filter(|(_, n)| CONTROLS.contains(&n.role()))
        .map(|(_, n)| name(&nodes, n))
        .collect();
    for wanted in [
        "Play",
        "Copy link",
        "Save picture…",
        "Open log…",
        "ψ",
        "θ = 89.9°",
        "dead zone",
        "expo",
        "Θ",
    ] {
        assert!(
            names.iter().any(|n| n.contains(wanted)),
            "no control named '{wanted}' in {names:?}"
        );
    }
}
