//! `PidController-describe <xml|html|guid>`: the generated modelDescription.xml and
//! documentation.
fn main() -> std::process::ExitCode {
    fmu_glue::xml::describe_main::<fmu_pid_controller::PidController>()
}
