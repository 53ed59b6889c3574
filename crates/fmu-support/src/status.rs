//! FMI 2.0 status codes (`fmi2Status`, fmi2FunctionTypes.h) as the functions return them,
//! and the FMI 3.0 ones (`fmi3Status`, fmi3PlatformTypes.h: the same codes, no Pending).

/// `fmi2Status`: a C enum, passed as a 32-bit integer (fmi-sys's type on Linux).
pub type Status = std::os::raw::c_uint;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;
pub const PENDING: Status = 5;

/// The standard's name of a status, for messages.
pub fn status_name(s: Status) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        FATAL => "fmi2Fatal",
        PENDING => "fmi2Pending",
        _ => "out-of-range status",
    }
}

/// The standard's name of an FMI 3.0 status (`fmi3Status`, same C type and codes as FMI
/// 2.0 up to Fatal), for messages.
pub fn status_name3(s: Status) -> &'static str {
    match s {
        OK => "fmi3OK",
        WARNING => "fmi3Warning",
        DISCARD => "fmi3Discard",
        ERROR => "fmi3Error",
        FATAL => "fmi3Fatal",
        _ => "out-of-range status",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmi3_names_follow_the_header_order() {
        let names: Vec<&str> = (0..6).map(status_name3).collect();
        let want = ["fmi3OK", "fmi3Warning", "fmi3Discard", "fmi3Error", "fmi3Fatal"];
        assert_eq!(names[..5], want);
        assert_eq!(names[5], "out-of-range status", "FMI 3.0 has no Pending");
    }

    #[test]
    fn names_follow_the_header_order() {
        let names: Vec<&str> = (0..7).map(status_name).collect();
        assert_eq!(
            names,
            [
                "fmi2OK",
                "fmi2Warning",
                "fmi2Discard",
                "fmi2Error",
                "fmi2Fatal",
                "fmi2Pending",
                "out-of-range status"
            ]
        );
    }
}
