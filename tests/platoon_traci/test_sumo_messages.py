"""SUMO's load errors reach the user on one line, naming the file and the position."""

from __future__ import annotations

import os
import re

import pytest

from platoon_traci.sumo_messages import capturing_stderr, messages, one_line
from studies.cli import main

ADDITIONAL_STDERR = (
    "Error: The lane nope_0 to use within the busStop 'x' is not known.\n"
    "Error: input ended before all started tags were ended; last tag started is 'busStop'\n"
    " In file '/tmp/bad.add.xml'\n"
    " At line/column 2/68.\n"
    "\n"
)


def test_messages_are_one_line_each_with_file_and_position_first():
    assert messages(ADDITIONAL_STDERR) == [
        "The lane nope_0 to use within the busStop 'x' is not known",
        "/tmp/bad.add.xml:2:68: input ended before all started tags were ended; last tag "
        "started is 'busStop'",
    ]


def test_the_exception_and_the_stderr_join_without_noise_or_repeats():
    joined = one_line(RuntimeError("Process Error"), ADDITIONAL_STDERR + "Quitting (on error).\n")
    assert "\n" not in joined and "Process Error" not in joined and "Quitting" not in joined
    assert joined.count("/tmp/bad.add.xml:2:68") == 1
    exc = RuntimeError("whitespace expected\n In file 'r.rou.xml'\n At line/column 2/35.\n")
    assert one_line(exc) == "r.rou.xml:2:35: whitespace expected"
    assert one_line(exc, "Error: whitespace expected In file 'r.rou.xml' At line/column 2/35.") == (
        "r.rou.xml:2:35: whitespace expected"
    )
    assert one_line(RuntimeError("")) == "RuntimeError"


def test_capturing_stderr_takes_what_c_code_writes_to_descriptor_2():
    with capturing_stderr() as captured:
        os.write(2, b"Error: from C\n")
    assert captured.text == "Error: from C\n"


@pytest.mark.sumo
@pytest.mark.parametrize(
    ("name", "text", "expected"),
    [
        (
            "bad.add.xml",
            '<additional><busStop id="x" lane="nope_0" startPos="0" endPos="10">',
            "input ended before all started tags were ended",
        ),
        ("bad.rou.xml", '<routes><vehicle id="a" depart="0"', "unexpected end of input"),
    ],
)
def test_sumo_load_errors_reach_the_user_on_one_line(tmp_path, capfd, name, text, expected):
    path = tmp_path / name
    path.write_text(text + "\n")
    option = "--additional" if name.endswith(".add.xml") else "--traffic"
    out = tmp_path / "out"
    code = main(["run", "--quiet", "--duration", "2", "--out", str(out), option, str(path)])
    err = capfd.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1, err
    assert err[0].startswith("platoon: error: SUMO could not load the scenario: ")
    assert re.search(rf"{re.escape(str(path))}:\d+:\d+: {expected}", err[0]), err[0]
    assert not out.exists() or not any(out.iterdir())
