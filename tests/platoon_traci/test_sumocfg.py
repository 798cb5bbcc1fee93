"""A user's .sumocfg: the five keys a run uses, and one warning line for every other key."""

from __future__ import annotations

import pytest

from platoon_traci.cycle import InputError
from platoon_traci.sumocfg import IGNORED_OTHER, read_sumocfg


def _config(tmp_path, body: str):
    (tmp_path / "n.net.xml").write_text("<net/>")
    (tmp_path / "d.rou.xml").write_text("<routes/>")
    path = tmp_path / "c.sumocfg"
    path.write_text(f"<configuration>{body}</configuration>")
    return read_sumocfg(path)


def test_every_key_but_the_five_is_listed_once_in_the_files_order(tmp_path):
    config = _config(
        tmp_path,
        '<input><net-file value="n.net.xml"/><route-files value="d.rou.xml"/>'
        '<gui-settings-file value="g.xml"/></input>'
        '<time><begin value="5"/><step-length value="0.5"/><end value="900"/></time>'
        '<processing><time-to-teleport value="300"/><lateral-resolution value="0.8"/>'
        "</processing>"
        '<seed value="7"/>'  # a key directly under <configuration>
        '<report><verbose value="true"/><verbose value="false"/></report>',
    )
    assert (config.begin_s, config.step_length_s) == (5.0, 0.5)
    assert config.ignored == (
        "gui-settings-file",
        "end",
        "time-to-teleport",
        "lateral-resolution",
        "seed",
        "verbose",
    )
    lines = config.warnings
    assert len(lines) == len(config.ignored)
    for key, line in zip(config.ignored, lines, strict=True):
        assert line.startswith(f"warning: {config.path}: {key} is ignored (") and line[-1] == ")"
        assert "\n" not in line
    assert lines[2].endswith("(the platoon switches teleports off)")
    assert lines[3].endswith(f"({IGNORED_OTHER})")


def test_a_configuration_of_the_five_keys_warns_of_nothing(tmp_path):
    config = _config(
        tmp_path,
        '<input><net-file value="n.net.xml"/><route-files value="d.rou.xml"/>'
        '<additional-files value="d.rou.xml"/></input><time><begin value="0"/>'
        '<step-length value="0.1"/></time>',
    )
    assert config.ignored == () and config.warnings == ()


def test_a_missing_file_is_still_an_input_error(tmp_path):
    with pytest.raises(InputError, match="names a file that does not exist"):
        _config(
            tmp_path, '<input><net-file value="n.net.xml"/><route-files value="x.xml"/></input>'
        )
