"""examples/ftc_results.py's own logic: when the `ftc` binary counts as stale."""
import os

import ftc_results


def test_a_cli_older_than_a_source_is_stale(tmp_path, monkeypatch):
    src = tmp_path / "crates" / "ftc-cli" / "src" / "main.rs"
    src.parent.mkdir(parents=True)
    src.write_text("fn main() {}\n")
    for d in ftc_results.CLI_SOURCES:
        (tmp_path / d).mkdir(parents=True, exist_ok=True)
    binary = tmp_path / "ftc"
    binary.write_text("")
    monkeypatch.setattr(ftc_results, "ROOT", tmp_path)
    monkeypatch.setattr(ftc_results, "FTC_BIN", binary)
    os.utime(src, (1000, 1000))
    os.utime(binary, (2000, 2000))
    assert not ftc_results.cli_is_stale()
    os.utime(src, (3000, 3000))
    assert ftc_results.cli_is_stale()
