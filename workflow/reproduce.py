"""`make reproduce`'s console: a short progress view of Snakemake, its full output in a log file (issue 25, item 7).

Usage: python workflow/reproduce.py SNAKEMAKE [snakemake arguments ...]

Snakemake's own output (every job's inputs, reason and command line: hundreds of kilobytes for the full DAG) goes
to ``logs/reproduce.log`` (``SEPIPE_REPRODUCE_LOG`` sets another path), replaced at each start. The console gets
one line whenever a job ends (on a terminal, rewritten in place, also when one starts), e.g.::

    reproduce: 12 of 70 jobs done (17 %), 2 min 05 s; running: simulate_case thesis/station_mass, make_tables thesis

Before it, ``snakemake --summary`` lists the DAG's outputs: those missing (deleted by hand, or removed by an
interrupted job) are named as targets beside ``all``, so that they are rebuilt even where Snakemake alone would
find "Nothing to be done" (:func:`missing_outputs`). The console ends with a line with the total time (or, when
Snakemake fails, the error lines of the log and its path). The exit status is Snakemake's; Ctrl-C stops
Snakemake (which stops its jobs) and exits with 130.
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

LOG = Path(os.environ.get("SEPIPE_REPRODUCE_LOG", "logs/reproduce.log"))
START = re.compile(r"^\s*(?:local)?(?:rule|checkpoint) (\w+):\s*$")
JOBID = re.compile(r"^\s+jobid: (\d+)\s*$")
WILDCARDS = re.compile(r"^\s+wildcards: (.*)$")
FINISHED = re.compile(r"^\s*Finished job(?:id)?:? (\d+)")
STEPS = re.compile(r"^\s*(\d+) of (\d+) steps \(\d+%\) done")
TOTAL = re.compile(r"^\s*total\s+(\d+)\s*$")
DATE = re.compile(r"^\[\w{3} \w{3} .*\d{4}\]\s*$")
RESOURCES = re.compile(r"^\s+resources: ")
ERROR = re.compile(r"(Error in rule|Exception|Error:|error:|Exiting because|LockException|MissingInput)")
NOTHING = "Nothing to be done"
TARGET = "all"  # the Snakefile's default rule: built along with the missing files named as targets


def clock(seconds: float) -> str:
    seconds = int(seconds)
    return f"{seconds // 60} min {seconds % 60:02d} s" if seconds >= 60 else f"{seconds} s"


class View:
    """The state shown: jobs done of total, the running ones, the time since the start."""

    def __init__(self, stream=sys.stdout):
        self.stream, self.tty = stream, stream.isatty()
        self.start = time.monotonic()
        self.done, self.total = 0, None
        self.running: dict[str, str] = {}  # jobid -> "rule wildcards"
        self._pending: list[str] | None = None  # [rule, jobid, wildcards] of a job being announced
        self.errors: list[str] = []
        self.nothing = False

    def feed(self, line: str) -> None:
        """Read one line of Snakemake's output; print the view when it changed."""
        changed = False
        if m := TOTAL.match(line):
            self.total = self.total or int(m.group(1))
        elif m := START.match(line):
            self._flush_pending()
            self._pending = [m.group(1), "", ""]
        elif self._pending is not None and (m := JOBID.match(line)):
            self._pending[1] = m.group(1)
        elif self._pending is not None and (m := WILDCARDS.match(line)):
            self._pending[2] = "/".join(v.split("=", 1)[-1] for v in m.group(1).split(", "))
        elif m := FINISHED.match(line):
            self._flush_pending()
            self.running.pop(m.group(1), None)
        elif m := STEPS.match(line):  # after each job's end: the line a log or a pipe gets
            self.done, self.total = int(m.group(1)), int(m.group(2))
            changed = True
        elif self._pending is not None and (not line.strip() or DATE.match(line) or RESOURCES.match(line)):
            changed = self._flush_pending() and self.tty  # a terminal also sees each start
        if NOTHING in line:
            self.nothing = True
        if ERROR.search(line):
            self.errors.append(line.rstrip())
        if changed:
            self.show()

    def _flush_pending(self) -> bool:
        if self._pending is None or not self._pending[1]:
            self._pending = None
            return False
        rule, jobid, wc = self._pending
        self._pending = None
        if rule == "all":
            return False
        self.running[jobid] = f"{rule} {wc}".strip()
        return True

    def line(self) -> str:
        total = "?" if self.total is None else str(self.total)
        share = f" ({100 * self.done / self.total:.0f} %)" if self.total else ""
        now = list(self.running.values())
        running = f"; running: {', '.join(now[:3])}{f' and {len(now) - 3} more' if len(now) > 3 else ''}" if now else ""
        return f"reproduce: {self.done} of {total} jobs done{share}, {clock(time.monotonic() - self.start)}{running}"

    def show(self) -> None:
        text = self.line()
        if self.tty:
            width = os.get_terminal_size(self.stream.fileno()).columns - 1 if hasattr(self.stream, "fileno") else 120
            self.stream.write("\r\033[K" + text[:max(width, 20)])
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def close(self, code: int, log: Path) -> None:
        if self.tty:
            self.stream.write("\r\033[K")
        took = clock(time.monotonic() - self.start)
        if code == 0 and self.nothing and not self.done:
            self.stream.write(f"reproduce: nothing to be done, every output is up to date ({took}); "
                              f"Snakemake's output: {log}\n")
        elif code == 0:
            self.stream.write(f"reproduce: done, {self.done} of {self.total or self.done} jobs in {took}; "
                              f"Snakemake's output: {log}\n")
        else:
            self.stream.write(f"reproduce: Snakemake failed (exit {code}) after {took}, {self.done} jobs done:\n")
            for err in dict.fromkeys(self.errors[-12:]):
                self.stream.write(f"  {err.strip()}\n")
            self.stream.write(f"  full output: {log}\n")
        self.stream.flush()


def missing_outputs(argv: list[str], log) -> tuple[list[str], int]:
    """(the DAG's output files that are missing, how many it has), from ``snakemake --summary`` with ``argv``.

    Snakemake rebuilds a missing file only when something downstream has to run anyway: an intermediate deleted
    by hand (a run folder's ``runs.csv``) or removed by an interrupted job, whose readers are up to date, stays
    missing ("Nothing to be done"). Named as targets, they are rebuilt, and what reads them after them."""
    res = subprocess.run([*argv, "--summary"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if res.returncode != 0:  # the real run will say why
        return [], 0
    lines = res.stdout.splitlines()  # Snakemake's own lines ("Building DAG of jobs...") come before the table
    head = next((k for k, line in enumerate(lines) if line.startswith("output_file\t")), len(lines))
    rows = [line.split("\t") for line in lines[head + 1:] if line.count("\t") >= 4]
    log.write(f"reproduce: snakemake --summary lists {len(rows)} outputs\n")
    return [r[0] for r in rows if r[4].strip() == "missing"], len(rows)


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    LOG.parent.mkdir(parents=True, exist_ok=True)
    view = View()
    with LOG.open("w", buffering=1) as log:
        missing, total = missing_outputs(argv, log)
        if missing and len(missing) < total:  # some deleted or interrupted: rebuild them (all missing: a fresh run)
            print(f"reproduce: {len(missing)} of {total} outputs missing (deleted, or left by an interrupted run); "
                  "rebuilding them and what depends on them", flush=True)
            log.write("reproduce: missing outputs made targets: " + " ".join(missing) + "\n")
            at = next((k + 1 for k, a in enumerate(argv) if Path(a).name == "snakemake"), 1)  # `python -m snakemake`
            argv = [*argv[:at], TARGET, *missing, *argv[at:]]  # before the options: some take several values
        proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1,
                                start_new_session=False)
        try:
            for line in proc.stdout:
                log.write(line)
                view.feed(line)
            code = proc.wait()
        except KeyboardInterrupt:  # Snakemake, in the same process group, got the SIGINT too: let it stop its jobs
            try:
                code = proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                proc.kill()
                code = proc.wait()
            view.close(128 + signal.SIGINT, LOG)
            return 128 + signal.SIGINT
    view.close(code, LOG)
    return code


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
