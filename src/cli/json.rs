//! The JSON the subcommands print: serde's values, pretty-printed with arrays of numbers (and
//! matrices) and records of scalars on one line each, so that a vector or a logged switch reads
//! as one (serde_json's own pretty printer puts every number on a line of its own).

use nalgebra::Matrix3;

use serde::Serialize;

use super::CliError;

/// A matrix as its three rows.
pub(super) fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]])
}

/// `value` as the contract's JSON.
pub(super) fn to_json(value: &impl Serialize) -> Result<String, CliError> {
    let value = serde_json::to_value(value)
        .map_err(|e| CliError::Failure(format!("cannot write JSON: {e}")))?;
    let mut out = String::new();
    write_json_value(&mut out, &value, 0);
    Ok(out)
}

/// Pretty JSON, but with arrays of numbers (and arrays of those: matrices) and records of
/// scalars on one line each, so that a vector or a logged switch reads as one.
fn write_json_value(out: &mut String, value: &serde_json::Value, indent: usize) {
    use serde_json::Value;
    fn is_flat(v: &Value) -> bool {
        match v {
            Value::Array(items) => items
                .iter()
                .all(|i| !i.is_object() && (!i.is_array() || is_flat(i))),
            _ => !v.is_object(),
        }
    }
    let scalars_only = |map: &serde_json::Map<String, Value>| {
        map.values().all(|v| !v.is_object() && !v.is_array())
    };
    match value {
        Value::Object(map) if !map.is_empty() && scalars_only(map) => {
            // A small record (a switch of the log): one line.
            out.push('{');
            for (k, (key, item)) in map.iter().enumerate() {
                if k > 0 {
                    out.push_str(", ");
                }
                out.push_str(&Value::String(key.clone()).to_string());
                out.push_str(": ");
                out.push_str(&item.to_string());
            }
            out.push('}');
        }
        Value::Object(map) if !map.is_empty() => {
            out.push_str("{\n");
            for (k, (key, item)) in map.iter().enumerate() {
                out.push_str(&"  ".repeat(indent + 1));
                out.push_str(&Value::String(key.clone()).to_string());
                out.push_str(": ");
                write_json_value(out, item, indent + 1);
                if k + 1 < map.len() {
                    out.push(',');
                }
                out.push('\n');
            }
            out.push_str(&"  ".repeat(indent));
            out.push('}');
        }
        Value::Array(items) if !items.is_empty() && !is_flat(value) => {
            out.push_str("[\n");
            for (k, item) in items.iter().enumerate() {
                out.push_str(&"  ".repeat(indent + 1));
                write_json_value(out, item, indent + 1);
                if k + 1 < items.len() {
                    out.push(',');
                }
                out.push('\n');
            }
            out.push_str(&"  ".repeat(indent));
            out.push(']');
        }
        Value::Array(items) => {
            out.push('[');
            for (k, item) in items.iter().enumerate() {
                if k > 0 {
                    out.push_str(", ");
                }
                write_json_value(out, item, indent);
            }
            out.push(']');
        }
        other => out.push_str(&other.to_string()),
    }
}
