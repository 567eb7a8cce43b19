"""Issue 25, item 7: `make reproduce` shows a short progress view (jobs done of total, the running ones, the time)
and keeps Snakemake's full output in logs/reproduce.log (workflow/reproduce.py)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SCRIPT = REPO / "workflow" / "reproduce.py"

# Snakemake 9's output for two jobs, as it writes it (the reasons and input lists of a real run are kilobytes)
OUTPUT = """Building DAG of jobs...
Job stats:
job                count
---------------  -------
simulate_case          1
extract_metrics        1
total                  2

Select jobs to execute...
Execute 1 jobs...

[Sat Dec 19 01:46:40 2026]
localrule simulate_case:
    input: {long}
    output: data/runs/thesis/baseline/runs.csv
    log: logs/simulate_case/thesis/baseline.log
    jobid: 3
    reason: Code has changed since last execution: {long}
    wildcards: preset=thesis, case=baseline
    resources: tmpdir=/tmp

[Sat Dec 19 01:46:43 2026]
Finished jobid: 3 (Rule: simulate_case)
1 of 2 steps (50%) done

[Sat Dec 19 01:46:43 2026]
localrule extract_metrics:
    jobid: 2
    resources: tmpdir=/tmp

[Sat Dec 19 01:46:57 2026]
Finished jobid: 2 (Rule: extract_metrics)
2 of 2 steps (100%) done
""".format(long=", ".join(f"src/sepipe/physics/module_{k}.py" for k in range(200)))


def fake_snakemake(tmp_path, text: str, code: int) -> Path:
    (tmp_path / "out.txt").write_text(text)
    fake = tmp_path / "snakemake"
    fake.write_text(f"#!{sys.executable}\nimport sys\nsys.stdout.write(open({str(tmp_path / 'out.txt')!r}).read())\n"
                    f"sys.exit({code})\n")
    fake.chmod(0o755)
    return fake


def run_view(tmp_path, text, code):
    fake = fake_snakemake(tmp_path, text, code)
    return subprocess.run([sys.executable, str(SCRIPT), str(fake), "-j2"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=60)


def test_the_console_gets_one_short_line_per_job_and_the_log_everything(tmp_path):
    res = run_view(tmp_path, OUTPUT, 0)
    assert res.returncode == 0, res.stderr
    lines = res.stdout.splitlines()
    assert len(lines) == 3 and all(len(line) < 200 for line in lines), res.stdout
    assert lines[0].startswith("reproduce: 1 of 2 jobs done (50 %), ")
    assert lines[1].startswith("reproduce: 2 of 2 jobs done (100 %), ") and "running" not in lines[1]
    assert lines[2].startswith("reproduce: done, 2 of 2 jobs in ") and "logs/reproduce.log" in lines[2]
    assert (tmp_path / "logs" / "reproduce.log").read_text().endswith(OUTPUT)  # Snakemake's output, whole


def test_a_running_job_is_named_with_its_wildcards():
    sys.path.insert(0, str(SCRIPT.parent))
    try:
        import reproduce
    finally:
        sys.path.pop(0)

    class Out(list):
        def write(self, text):
            self.append(text)

        def flush(self):
            pass

        def isatty(self):
            return False

    view = reproduce.View(Out())
    head = OUTPUT.split("[Sat Dec 19 01:46:43 2026]\nFinished jobid: 3")[0]
    for line in head.splitlines(keepends=True):
        view.feed(line)
    assert view.total == 2 and list(view.running.values()) == ["simulate_case thesis/baseline"]
    assert "running: simulate_case thesis/baseline" in view.line()


def test_a_failure_shows_the_error_lines_and_the_log(tmp_path):
    failing = OUTPUT.split("[Sat Dec 19 01:46:43 2026]\nFinished jobid: 3")[0] + (
        "Error in rule simulate_case:\n    jobid: 3\n    log: logs/simulate_case/thesis/baseline.log\n"
        "Exiting because a job execution failed. Look below for error messages\n")
    res = run_view(tmp_path, failing, 1)
    assert res.returncode == 1
    lines = res.stdout.splitlines()
    assert lines[0].startswith("reproduce: Snakemake failed (exit 1) after ")
    assert any("Error in rule simulate_case" in ln for ln in lines) and lines[-1].endswith("logs/reproduce.log")


def test_nothing_to_do_says_so(tmp_path):
    res = run_view(tmp_path, "Building DAG of jobs...\nNothing to be done (all requested files are present and up "
                             "to date).\n", 0)
    assert res.returncode == 0 and res.stdout.startswith("reproduce: nothing to be done, every output is up to date")


def test_missing_outputs_become_targets_before_the_options(tmp_path):
    # issue 25, item 2: an intermediate deleted by hand, or removed by an interrupted job, whose readers are up
    # to date is never rebuilt by Snakemake alone; reproduce.py names it as a target (with `all`)
    summary = ("Config file workflow/pipeline.yaml is extended by additional config specified via the command "
               "line.\nBuilding DAG of jobs...\noutput_file\tdate\trule\tlog-file(s)\tstatus\tplan\n"
               "data/catalog.csv\tSat Dec 19 02:05:01 2026\tcollect_catalog\tlogs/c.log\tok\tno update\n"
               "data/runs/thesis/baseline/runs.csv\t-\tsimulate_case\tlogs/s.log\tmissing\tupdate pending\n")
    (tmp_path / "summary.txt").write_text(summary)
    fake = tmp_path / "snakemake"
    fake.write_text(f"#!{sys.executable}\nimport sys\n"
                    f"if '--summary' in sys.argv: sys.stdout.write(open({str(tmp_path / 'summary.txt')!r}).read())\n"
                    f"else: open({str(tmp_path / 'argv.txt')!r}, 'w').write(' '.join(sys.argv[1:]))\n")
    fake.chmod(0o755)
    res = subprocess.run([sys.executable, str(SCRIPT), str(fake), "-j2", "--configfile", "x.yaml"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    assert res.stdout.startswith("reproduce: 1 of 2 outputs missing")
    assert (tmp_path / "argv.txt").read_text() == "all data/runs/thesis/baseline/runs.csv -j2 --configfile x.yaml"
    # run through an interpreter (`python -m snakemake` in the tests): the targets still follow "snakemake"
    res = subprocess.run([sys.executable, str(SCRIPT), sys.executable, str(fake), "-j2"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 0 and (tmp_path / "argv.txt").read_text() == "all data/runs/thesis/baseline/runs.csv -j2"


def test_a_fresh_clone_is_not_taken_for_a_partial_deletion(tmp_path):
    # every output missing: Snakemake builds all of them as it is; the table's header is not an output
    summary = ("Building DAG of jobs...\noutput_file\tdate\trule\tlog-file(s)\tstatus\tplan\n"
               "data/catalog.csv\t-\tcollect_catalog\t-\tmissing\tupdate pending\n"
               "data/runs/thesis/baseline/runs.csv\t-\tsimulate_case\t-\tmissing\tupdate pending\n")
    (tmp_path / "summary.txt").write_text(summary)
    fake = tmp_path / "snakemake"
    fake.write_text(f"#!{sys.executable}\nimport sys\n"
                    f"if '--summary' in sys.argv: sys.stdout.write(open({str(tmp_path / 'summary.txt')!r}).read())\n"
                    f"else: open({str(tmp_path / 'argv.txt')!r}, 'w').write(' '.join(sys.argv[1:]))\n")
    fake.chmod(0o755)
    res = subprocess.run([sys.executable, str(SCRIPT), str(fake), "-j2"], cwd=tmp_path, capture_output=True,
                         text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    assert "outputs missing" not in res.stdout and (tmp_path / "argv.txt").read_text() == "-j2"
    assert "snakemake --summary lists 2 outputs" in (tmp_path / "logs" / "reproduce.log").read_text()
