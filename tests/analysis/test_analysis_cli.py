"""``python -m analysis`` from the user's side: a report on good input, one clear line on bad."""

from __future__ import annotations

from analysis.__main__ import main


def test_cli_builds_a_report(tmp_path, paper_runs, capsys):
    runs = paper_runs(strategies=("eco", "dmpc"))
    notes = tmp_path / "notes.md"
    notes.write_text("Ideal world, no SUMO.")
    code = main(
        [
            "--eco",
            str(runs["eco"]),
            "--dmpc",
            str(runs["dmpc"]),
            "--out",
            str(tmp_path / "out"),
            "--notes",
            str(notes),
        ]
    )
    assert code == 0
    assert capsys.readouterr().out.strip().endswith("report.md")
    assert "Ideal world, no SUMO." in (tmp_path / "out" / "report.md").read_text()


def test_cli_on_a_folder_that_is_not_a_run(tmp_path, capsys):
    code = main(["--eco", str(tmp_path / "nothing"), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1
    assert len(err) == 1 and err[0].startswith("error: ") and "no summary.json" in err[0]


def test_cli_without_runs(tmp_path, capsys):
    assert main(["--out", str(tmp_path / "out")]) == 2
    assert "at least one run folder" in capsys.readouterr().err
