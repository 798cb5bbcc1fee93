"""One table of the reports `platoon report` builds (``analysis.report_kinds``): which kind each
folder is, in the table's order, and the one clear error when none is."""

from __future__ import annotations

from pathlib import Path

import pytest

from analysis.faults import rebuild_faults_report
from analysis.predictors_report import PredictorRun
from analysis.report_kinds import REPORT_KINDS, ReportRequest, report_kind
from analysis.runs import RunFormatError
from analysis.safety_report import SafetyRun


def _folder(root: Path, *files: str) -> Path:
    root.mkdir(parents=True, exist_ok=True)
    for name in files:
        (root / name).write_text("")
    return root


def _kind(*folders: Path, **options) -> str:
    return report_kind(ReportRequest(tuple(folders), folders[0] / "report", **options)).name


@pytest.mark.parametrize(
    ("files", "expected"),
    [
        (("study.csv", "study.json", "results.parquet"), "study"),
        (("safety.csv", "results.parquet"), "safety"),
        (("predictors.csv", "results.parquet"), "predictors"),
        (("faults.csv", "results.parquet"), "faults"),
        (("results.parquet",), "sweep"),  # no run under it: not one run per strategy
        (("study.csv",), "paper"),  # half a study: the paper's report says what is missing
    ],
)
def test_each_folder_is_the_kind_its_files_say(tmp_path, files, expected):
    assert _kind(_folder(tmp_path / "f", *files)) == expected


def test_a_compared_folder_is_the_papers_and_with_by_a_sweep(tmp_path, fake_run):
    compared = _folder(tmp_path / "compare", "results.parquet")
    for strategy in ("eco", "dmpc"):
        fake_run(compared / strategy, strategy, {"truck0": 1.0}, 5.0, {})
    assert _kind(compared) == "paper"
    assert _kind(compared, by=("strategy",)) == "sweep"


def test_the_papers_tables_or_several_folders_make_the_papers_report(tmp_path):
    study = _folder(tmp_path / "s", "study.csv", "study.json", "results.parquet")
    assert _kind(study, sweep_csv=tmp_path / "sweep.csv") == "paper"
    assert _kind(study, study) == "paper"


def test_no_kind_names_every_known_kind(tmp_path):
    folder = _folder(tmp_path / "runs")
    with pytest.raises(ValueError) as caught:
        _kind(folder, folder, by=("gap",))
    message = str(caught.value)
    assert message.startswith(f"no report for {folder}, {folder} with --by; the known kinds are")
    assert [k.name for k in REPORT_KINDS if f"{k.name}: " not in message] == []
    assert "\n" not in message


def test_a_kind_says_what_it_wrote(tmp_path):
    kinds = {k.name: k for k in REPORT_KINDS}
    report = tmp_path / "out" / "report.md"
    assert kinds["study"].wrote(report) == (
        f"wrote {report}, {tmp_path / 'out' / 'study.json'} and {tmp_path / 'out' / 'figures'}/"
    )
    assert kinds["safety"].wrote(tmp_path / "safety.md") == (
        f"wrote {tmp_path / 'safety.md'} and {tmp_path / 'figures'}/"
    )


def test_a_study_run_is_read_from_its_folder_in_the_grid():
    assert SafetyRun.from_folder("motorway/seed42/eco/before") == SafetyRun(
        "motorway", 42, "eco", "before", "motorway/seed42/eco/before"
    )
    assert PredictorRun.from_folder("highway/seed7/dmpc/v2v").seed == 7
    with pytest.raises(RunFormatError, match="is not <scenario>/seed<seed>/<strategy>/<model>"):
        SafetyRun.from_folder("motorway/42/eco/before")


def test_a_fault_study_without_results_is_refused(tmp_path):
    with pytest.raises(ValueError, match="cannot read"):
        rebuild_faults_report(_folder(tmp_path / "f", "faults.csv"), tmp_path / "out")
