//! The build options `--options` compares: each a scratch Cargo profile and RUSTFLAGS.

use crate::fmu::FMU_PROFILE;

/// One way to build the FMU binaries.
#[derive(Clone, Copy)]
pub(super) struct Variant {
    /// Short name: table headings.
    pub(super) name: &'static str,
    /// What it changes, for the table.
    pub(super) what: &'static str,
    /// The scratch profile it builds in (variants differing only in link arguments share one).
    pub(super) profile: &'static str,
    /// The profile that one inherits: `release` (with `lto = false`, the settings before: cargo
    /// ran no LTO for the `["cdylib", "rlib"]` crates) or [`FMU_PROFILE`] (what ships).
    pub(super) inherits: &'static str,
    /// `lto` of the scratch profile; None keeps the inherited one.
    pub(super) lto: Option<&'static str>,
    /// More settings, `key=value` as under `[profile.<name>]` of Cargo.toml.
    pub(super) settings: &'static [&'static str],
    /// rustc arguments for the FMU crate itself, where the link happens (`cargo rustc -- …`).
    pub(super) rustc_args: &'static [&'static str],
    /// Give `rustc_args` only on the ELF targets (linux64, aarch64-linux).
    pub(super) elf_only: bool,
    /// Build with `FMU_NO_STRIP=1` (keeps the symbol table).
    pub(super) no_strip: bool,
}

/// The settings before; every option below changes one thing of it, or says what it adds to.
pub(super) const BEFORE: Variant = Variant {
    name: "before",
    what: "release settings (opt-level 3, codegen-units 1), no LTO: how the FMUs were built",
    profile: "fmu-size-before",
    inherits: "release",
    lto: Some("false"),
    settings: &[],
    rustc_args: &[],
    elf_only: false,
    no_strip: false,
};
pub(super) const FAT: Variant = Variant {
    name: "lto-fat",
    what: "lto = \"fat\"",
    profile: "fmu-size-fat",
    lto: Some("\"fat\""),
    ..BEFORE
};

/// opt-level "s" for the FMU crates (fmu-glue and the four shells).
pub(super) const S_FMU: [&str; 5] = [
    "package.fmu-glue.opt-level=\"s\"",
    "package.fmu-ftc-controller.opt-level=\"s\"",
    "package.fmu-smc-ndo-controller.opt-level=\"s\"",
    "package.fmu-quadrotor-plant.opt-level=\"s\"",
    "package.fmu-attitude-reference.opt-level=\"s\"",
];
/// opt-level "z" for the FMU crates.
pub(super) const Z_FMU: [&str; 5] = [
    "package.fmu-glue.opt-level=\"z\"",
    "package.fmu-ftc-controller.opt-level=\"z\"",
    "package.fmu-smc-ndo-controller.opt-level=\"z\"",
    "package.fmu-quadrotor-plant.opt-level=\"z\"",
    "package.fmu-attitude-reference.opt-level=\"z\"",
];
/// opt-level "s" for the FMU crates and ftc-core.
pub(super) const S_FMU_CORE: [&str; 6] =
    [S_FMU[0], S_FMU[1], S_FMU[2], S_FMU[3], S_FMU[4], "package.ftc-core.opt-level=\"s\""];
pub(super) const ICF: [&str; 1] = ["-Clink-arg=-Wl,--icf=all"];
pub(super) const FAT_S_FMU_CORE: Variant = Variant {
    name: "fat+s-fmu-core",
    what: "lto = \"fat\", opt-level = \"s\" for the FMU crates and ftc-core",
    profile: "fmu-size-fat-s-fmu-core",
    settings: &S_FMU_CORE,
    ..FAT
};

/// The options: each alone on top of `before`, combinations with fat LTO, then what ships.
/// The first is the reference of the "vs before" columns.
pub(super) const VARIANTS: [Variant; 21] = [
    BEFORE,
    Variant {
        name: "lto-thin",
        what: "LTO as `release` declares it (thin), which cargo skipped for the cdylib+rlib crates",
        profile: "fmu-size-thin",
        lto: None,
        ..BEFORE
    },
    FAT,
    Variant {
        name: "cgu-16",
        what: "codegen-units = 16 (shows what release's codegen-units = 1 saves)",
        profile: "fmu-size-cgu16",
        settings: &["codegen-units=16"],
        ..BEFORE
    },
    Variant {
        name: "s-fmu",
        what: "opt-level = \"s\" for the FMU crates (fmu-glue and the four shells)",
        profile: "fmu-size-s-fmu",
        settings: &S_FMU,
        ..BEFORE
    },
    Variant {
        name: "s-fmu-core",
        what: "opt-level = \"s\" for the FMU crates and ftc-core",
        profile: "fmu-size-s-fmu-core",
        settings: &S_FMU_CORE,
        ..BEFORE
    },
    Variant {
        name: "s",
        what: "opt-level = \"s\" for every crate",
        profile: "fmu-size-s",
        settings: &["opt-level=\"s\""],
        ..BEFORE
    },
    Variant {
        name: "z",
        what: "opt-level = \"z\" for every crate",
        profile: "fmu-size-z",
        settings: &["opt-level=\"z\""],
        ..BEFORE
    },
    Variant {
        name: "no-strip",
        what: "without -Wl,--strip-all (FMU_NO_STRIP=1)",
        no_strip: true,
        ..BEFORE
    },
    Variant {
        name: "no-gc-sections",
        what: "-C link-dead-code: rustc then leaves out its -Wl,--gc-sections",
        rustc_args: &["-Clink-dead-code"],
        ..BEFORE
    },
    Variant {
        name: "ld-O0",
        what: "-Wl,-O0 after rustc's -Wl,-O1 (shows what -O1 saves)",
        rustc_args: &["-Clink-arg=-Wl,-O0"],
        ..BEFORE
    },
    Variant {
        name: "icf",
        what: "-Wl,--icf=all on linux64 and aarch64-linux (lld); win64's GNU ld has no ICF",
        rustc_args: &ICF,
        elf_only: true,
        ..BEFORE
    },
    Variant {
        name: "thin+s-fmu",
        what: "thin LTO, opt-level = \"s\" for the FMU crates",
        profile: "fmu-size-thin-s-fmu",
        lto: None,
        settings: &S_FMU,
        ..BEFORE
    },
    Variant {
        name: "fat+s-fmu",
        what: "lto = \"fat\", opt-level = \"s\" for the FMU crates",
        profile: "fmu-size-fat-s-fmu",
        settings: &S_FMU,
        ..FAT
    },
    Variant {
        name: "fat+z-fmu",
        what: "lto = \"fat\", opt-level = \"z\" for the FMU crates",
        profile: "fmu-size-fat-z-fmu",
        settings: &Z_FMU,
        ..FAT
    },
    FAT_S_FMU_CORE,
    Variant {
        name: "fat+s",
        what: "lto = \"fat\", opt-level = \"s\" for every crate",
        profile: "fmu-size-fat-s",
        settings: &["opt-level=\"s\""],
        ..FAT
    },
    Variant {
        name: "fat+z",
        what: "lto = \"fat\", opt-level = \"z\" for every crate",
        profile: "fmu-size-fat-z",
        settings: &["opt-level=\"z\""],
        ..FAT
    },
    Variant {
        name: "fat+icf",
        what: "lto = \"fat\", -Wl,--icf=all on linux64 and aarch64-linux",
        rustc_args: &ICF,
        elf_only: true,
        ..FAT
    },
    Variant {
        name: "fat+s-fmu-core+icf",
        what: "lto = \"fat\", opt-level = \"s\" for the FMU crates and ftc-core, --icf=all (ELF)",
        rustc_args: &ICF,
        elf_only: true,
        ..FAT_S_FMU_CORE
    },
    Variant {
        name: "shipped",
        what: "profile fmu-release of Cargo.toml, as cargo xtask fmu builds it",
        profile: "fmu-size-shipped",
        inherits: FMU_PROFILE,
        lto: None,
        ..BEFORE
    },
];
