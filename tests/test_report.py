"""`uniact eval report`: docs/RESULTS.md from the three result files, with the paper comparison."""

import json

from uniact_core.evaluation.report import _mark, table1_comparison, table2_comparison, write_report


def _row(r1, r1_interval=0.0, fid=0.5):
    return {"fid": fid, "diversity": [1.0, 0.01], "mm_dist": 0.8, "r1": [r1, r1_interval], "r2": [r1 + 0.1, 0.0],
            "r3": [r1 + 0.2, 0.0], "success_pct": 100.0}  # fmt: skip


def _generation():
    return {
        "config": {"models": {"ours": "models/generator", "0.25x codes": "runs/gen_c3840"}, "clips": 8, "seconds": 10.0,
                   "replications": 20, "seed": 0, "tracker": "beyondmimic"},
        "made": {"commit": "abc1234", "date": "2026-12-12 17:00 UTC", "machine": "test machine"},
        "cases": {"text": 8},
        "tables": {"text": {"ground truth": _row(0.9, fid=0.0), "ours": _row(0.40, 0.01, fid=0.2),
                            "0.25x codes": _row(0.30, 0.01, fid=0.3)}},
    }  # fmt: skip


def test_marks_follow_the_paper_sign_and_the_intervals():
    assert _mark(+0.1, +2.0) == "✓" and _mark(-0.1, +2.0) == "✗"
    assert _mark(0.0, 1.0) == "=" and _mark(0.1, 0.0) == "="
    assert _mark(0.01, 1.0, ours_interval=0.02) == "≈"


def test_table1_agreement_of_ours_against_an_ablation():
    text = table1_comparison(_generation())
    # the one ablation not evaluated is named, so its missing row is not read as agreement
    assert "No row of ours for the ablation generators 'downsample 4'" in text
    assert "'0.25x codes'" not in text.split("No row of ours")[1]
    assert "| text | paper: Ours (0.25× codes) | 1.84 |" in text
    assert "| text | ours: ours | 0.2 | 1 | 0.8 | 40.0 |" in text  # R@k in % as in the paper
    row = next(line for line in text.splitlines() if "ours vs 0.25x codes" in line)
    cells = [c.strip() for c in row.strip("|").split("|")][2:]
    # FID lower (paper: lower too) ✓; Diversity the same = ; R@1 40 vs 30 outside ±1+1 ✓
    assert cells[0] == "✓" and cells[1] == "=" and cells[3] == "✓"
    worse = _generation()
    worse["tables"]["text"]["ours"]["r1"] = [0.29, 0.01]
    row = next(line for line in table1_comparison(worse).splitlines() if "ours vs 0.25x codes" in line)
    assert [c.strip() for c in row.strip("|").split("|")][5] == "≈"  # 29 vs 30 within ±2


def test_table2_agreement_fsq_against_raw():
    cell = {"n": 10, "mpjpe_cm": 5.0, "body_vel_err_cm_s": 30.0, "success_rate": 100.0}
    raw = {"n": 10, "mpjpe_cm": 4.0, "body_vel_err_cm_s": 60.0, "success_rate": 50.0}
    tracking = {"table": [
        {"tracker": "beyondmimic", "route": "fsq", **{s: cell for s in ("low_quality", "unseen", "reconstruction")}},
        {"tracker": "beyondmimic", "route": "raw", **{s: raw for s in ("low_quality", "unseen", "reconstruction")}},
    ]}  # fmt: skip
    row = next(line for line in table2_comparison(tracking).splitlines() if line.startswith("| FSQ vs raw"))
    cells = [c.strip() for c in row.strip("|").split("|")][1:]
    # (a): paper FSQ has lower MPJPE (ours higher ✗), lower velocity error ✓, higher success ✓
    assert cells[:3] == ["✗", "✓", "✓"]
    # (c): the paper's FSQ is worse in MPJPE on reconstruction, as ours is ✓; both succeed 100 % there, ours not
    assert cells[6] == "✓"
    assert "No row of ours for the ablation tokenizers '0.25x codes', 'downsample 4'" in table2_comparison(tracking)


def test_report_has_every_section_machine_commit_and_says_what_is_missing(tmp_path):
    results = tmp_path / "results"
    results.mkdir()
    (results / "generation.json").write_text(json.dumps(_generation()))
    (results / "generation.md").write_text("| modality | method |\n|---|---|\n| text | ours |\n")
    (results / "latency.json").write_text(json.dumps({"markdown": "| chunk | Model latency |\n|---|---|\n| 2 | 33 |"}))
    (results / "bas_real.json").write_text(json.dumps({"markdown": "| generator | clips | BAS ↑ |\n|---|---:|---:|\n| ours | 40 | 0.25 |"}))
    out = tmp_path / "RESULTS.md"
    write_report(results, out)
    text = out.read_text()
    assert "cores" in text and "commit" in text
    assert "_Computed at commit abc1234, 2026-12-12 17:00 UTC, on test machine._" in text  # the table's own stamp
    assert "Generators: **ours** = `models/generator`, **0.25x codes** = `runs/gen_c3840`. Test clips per modality: text 8" in text
    assert "### Against the paper's Table 1" in text and "| text | ours |" in text
    assert f"_not produced: `{results / 'tracking.md'}` is missing_" in text
    assert "| 2 | 33 |" in text
    assert "## Table 1, held-out real songs (Beat Align Score)\n\n| generator | clips | BAS ↑ |" in text
    assert f"_not produced: `{results / 'generation_real.md'}` is missing_" in text


def test_keep_rewrites_the_tables_that_were_re_run_and_keeps_the_others(tmp_path):
    results = tmp_path / "results"
    results.mkdir()
    (results / "latency.json").write_text(json.dumps({"markdown": "| chunk | Model latency |\n|---|---|\n| 2 | 33 |"}))
    (results / "bas_real.json").write_text(json.dumps({"markdown": "| generator | BAS |\n|---|---:|\n| ours | 0.25 |"}))
    out = tmp_path / "RESULTS.md"
    write_report(results, out)
    (results / "bas_real.json").unlink()
    (results / "latency.json").write_text(json.dumps({"markdown": "| chunk | Model latency |\n|---|---|\n| 2 | 21 |"}))
    write_report(results, out, keep=True)
    text = out.read_text()
    assert "| 2 | 21 |" in text and "| 2 | 33 |" not in text  # re-run: replaced
    assert "## Table 1, held-out real songs (Beat Align Score)\n\n| generator | BAS |\n|---|---:|\n| ours | 0.25 |" in text  # kept
    assert f"_not produced: `{results / 'tracking.md'}` is missing_" in text  # never produced: still said so
    write_report(results, out)  # without keep a missing table is said missing
    assert f"_not produced: `{results / 'bas_real.json'}` is missing_" in out.read_text()


def test_levers_section_labels_each_arm_from_its_own_run(tmp_path):
    """One run per arm: the row's lever comes from the run's configuration (an explicit weight, the
    generator's recorded default, the search), ordered none, guidance, search, both, whatever the files."""
    results = tmp_path / "results"
    results.mkdir()
    made = {"commit": "abc1234", "date": "2026-12-25 15:00 UTC", "machine": "test machine"}

    def walks(config, root_error):
        row = {"root_error_m": [root_error, 0.1], "turn_r": [0.5, 0.2], "success_pct": 25.0, "fid": 0.05}
        return {"config": {"models": {"v7": "models/generator"}, **config}, "made": made, "cases": {"trajectory": 64},
                "tables": {"trajectory": {"ground truth": {"root_error_m": [0.0, 0.0], "success_pct": 51.6}, "v7": row}}}  # fmt: skip

    runs = {"both": walks({"search": 4, "search_horizon": 1.0, "default_guidance": {"v7": {"trajectory": 2.0}}}, 1.28),
            "none": walks({"guidance": 1.0}, 2.04), "guidance": walks({"guidance": 2.0}, 1.92),
            "search": walks({"guidance": 1.0, "search": 4, "search_horizon": 1.0}, 1.54)}  # fmt: skip
    for arm, run in runs.items():
        (results / f"levers_walks_{arm}.json").write_text(json.dumps(run))
    (results / "levers_songs_none.json").write_text(json.dumps({"guidance": None, "search": 1, "made": made, "models": {
        "v7": {"bas": [0.245, 0.05], "bas_half_beat": [0.25, 0.055], "margin": [-0.004, 0.086]}}}))  # fmt: skip
    (results / "levers_demo_search.json").write_text(json.dumps({  # several modalities: columns say whose metric
        "config": {"models": {"v7": "models/generator"}, "guidance": 1.0, "search": 4}, "made": made,
        "tables": {"text": {"v7": {"r1": [0.41, 0.0], "fid": 0.5}}, "music": {"v7": {"r1": [0.09, 0.0], "bas": [0.34, 0.05]}}},
        "held_out": {"paraphrases": {"rows": {"v7": {"pass_pct": [61.5, 8.1]}}}}}))  # fmt: skip
    out = tmp_path / "RESULTS.md"
    write_report(results, out)
    demo = out.read_text().split("**demo**", 1)[1].split("**songs**")[0]
    assert "| generator | levers | text R@1 ↑ | music R@1 ↑ | music BAS ↑ | paraphrases pass % ↑ |" in demo
    assert "| v7 | no guidance + search 4, one chunk | 0.410 ± 0.000 | 0.090 ± 0.000 | 0.340 ± 0.050 | 61.5 ± 8.1 |" in demo
    text = out.read_text().split("## Table 1, the generator's levers: guidance and search\n", 1)[1].split("\n## ")[0]
    rows = [line for line in text.splitlines() if line.startswith("| v7 |")]
    assert rows == [
        "| v7 | no guidance | 2.040 ± 0.100 | 0.500 ± 0.200 | 25.0 | 0.050 |",
        "| v7 | guidance W = 2 | 1.920 ± 0.100 | 0.500 ± 0.200 | 25.0 | 0.050 |",
        "| v7 | no guidance + search 4, 1 s horizon | 1.540 ± 0.100 | 0.500 ± 0.200 | 25.0 | 0.050 |",
        "| v7 | recorded default guidance (trajectory W = 2) + search 4, 1 s horizon | 1.280 ± 0.100 | 0.500 ± 0.200 | 25.0 | 0.050 |",
        "| v7 | no guidance + search 4, one chunk | 0.410 ± 0.000 | 0.090 ± 0.000 | 0.340 ± 0.050 | 61.5 ± 8.1 |",
        "| v7 | no guidance | 0.245 ± 0.050 | 0.250 ± 0.055 | -0.004 ± 0.086 |",
    ]
    assert "(trajectory 64 clips)" in text
    assert "| ground truth | - | 0.000 ± 0.000 | - | 51.6 | - |" in text and text.count("ground truth") == 1  # once per set
    for path in results.glob("levers_*.json"):
        path.unlink()
    write_report(results, out, keep=True)  # no lever run now: the section as it was
    assert "| v7 | guidance W = 2 | 1.920 ± 0.100" in out.read_text()
