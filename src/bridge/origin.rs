//! Which pages may open the bridge's WebSocket: a browser names the page's origin in every
//! WebSocket handshake (`Origin: http://host:port`), and a page from anywhere else must not
//! read a vehicle's telemetry off a user's machine.

/// The origins allowed: every page served from this machine's loopback names (`localhost`,
/// `127.0.0.1`, `[::1]`, any port, http or https), and those the user lists.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct OriginPolicy {
    /// Origins allowed besides loopback ones, as `scheme://host[:port]`.
    pub also: Vec<String>,
}

impl OriginPolicy {
    /// Whether a handshake with this `Origin` header is let through. One without the header
    /// comes from a program, not a page (browsers always send it), and is let through: the
    /// bridge listens on loopback unless told otherwise.
    pub fn allows(&self, origin: Option<&str>) -> bool {
        let Some(origin) = origin else {
            return true;
        };
        let origin = origin.trim().trim_end_matches('/');
        if self.also.iter().any(|o| o.trim_end_matches('/') == origin) {
            return true;
        }
        let Some(rest) = origin
            .strip_prefix("http://")
            .or_else(|| origin.strip_prefix("https://"))
        else {
            return false;
        };
        let host = if let Some(v6) = rest.strip_prefix('[') {
            match v6.split_once(']') {
                Some((host, port)) if port.is_empty() || is_port(port) => host,
                _ => return false,
            }
        } else {
            match rest.split_once(':') {
                Some((host, port)) if is_port(port) => host,
                Some(_) => return false,
                None => rest,
            }
        };
        matches!(host, "localhost" | "127.0.0.1" | "::1")
    }
}

fn is_port(s: &str) -> bool {
    s.strip_prefix(':')
        .unwrap_or(s)
        .parse::<u16>()
        .is_ok_and(|_| !s.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loopback_pages_and_listed_origins_pass_and_others_do_not() {
        let policy = OriginPolicy {
            also: vec!["https://docs.example.org".to_string()],
        };
        for ok in [
            "http://127.0.0.1:8765",
            "http://localhost:3000",
            "http://localhost",
            "https://[::1]:8443",
            "https://docs.example.org",
            "https://docs.example.org/",
        ] {
            assert!(policy.allows(Some(ok)), "{ok}");
        }
        assert!(policy.allows(None), "a program, not a page");
        for refused in [
            "http://evil.example",
            "http://localhost.evil.example",
            "http://127.0.0.1.evil.example:80",
            "http://127.0.0.1:80@evil.example",
            "null",
            "file://",
            "https://docs.example.org.evil",
            "http://[::1]evil",
        ] {
            assert!(!policy.allows(Some(refused)), "{refused}");
        }
    }
}
