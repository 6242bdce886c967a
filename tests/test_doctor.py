"""Tests of ``acrg-bench doctor``: the report's fields and the sub-command's registration."""

from __future__ import annotations

import argparse

from acrg_bullet.tools.doctor import add_doctor_command, format_report, run_doctor


def test_doctor_reports_backends_speed_and_choice():
    report = run_doctor(sizes=(64,), frames=3, echo=False)
    assert report["pybullet"]["version"] != "unknown"
    assert report["backends"]["tiny"]["64"]["fps"] > 0
    assert report["segmentation_sane"], report["problems"]
    assert report["auto"]["64"]["backend"] in ("egl", "tiny") and report["auto"]["64"]["reason"]
    if report["egl"]["loads"]:
        assert report["agreement"]["64"]["mask_min"] > 0.9
    text = format_report(report)
    assert "auto at 64 px" in text and "segmentation sane: yes" in text


def test_doctor_command_registers_on_subparsers():
    ap = argparse.ArgumentParser()
    add_doctor_command(ap.add_subparsers(dest="command"))
    args = ap.parse_args(["doctor", "--sizes", "96", "--frames", "2", "--json"])
    assert args.sizes == [96] and args.frames == 2 and args.json and callable(args.fn)
