"""Remove Snakemake's lock of this workflow folder when no Snakemake process is running in it (`make reproduce`).

A reproduction killed hard (SIGKILL, a closed terminal, a power cut) leaves `.snakemake/locks/` behind, and the
next `snakemake` stops with LockException. This script runs `snakemake --unlock` only when the lock exists and no
live process whose working directory is this folder has "snakemake" in its command line (read from /proc; where
there is no /proc it does nothing and says so). A lock held by a running reproduction is left alone. Job
scripts (`.snakemake/scripts/...`) are not Snakemake: those a killed Snakemake left running are stopped first.
Usage: python workflow/unlock_stale.py SNAKEMAKE_EXECUTABLE
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path


JOB_SCRIPT = ".snakemake/scripts/"  # a rule's script, as Snakemake runs it: not Snakemake itself
WAIT_S = 10.0  # for orphaned job scripts to end after SIGTERM


def processes_here(folder: Path) -> list[tuple[int, str]]:
    """(pid, command line) of the live processes, other than this one, whose working directory is ``folder``
    and whose command line names snakemake (Snakemake itself, or a job script it started)."""
    me, found = os.getpid(), []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit() or int(proc.name) == me:
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            if "snakemake" in cmd and "unlock_stale" not in cmd and Path(os.readlink(proc / "cwd")) == folder:
                found.append((int(proc.name), cmd))
        except OSError:  # gone, or not ours to read
            continue
    return found


def snakemake_running_here(folder: Path) -> bool:
    """Whether Snakemake itself (not one of its job scripts) runs with ``folder`` as working directory."""
    return any(JOB_SCRIPT not in cmd for _, cmd in processes_here(folder))


def stop_orphaned_jobs(folder: Path) -> list[int]:
    """Job scripts left running here by a Snakemake killed with SIGKILL: SIGTERM, then wait up to
    :data:`WAIT_S` seconds for them to end (SIGKILL after). A job started by a recent Snakemake stops itself
    within a second (sepipe.pipeline.jobguard); this catches the others. Returns their pids."""
    orphans = [pid for pid, cmd in processes_here(folder) if JOB_SCRIPT in cmd]
    for pid in orphans:
        try:
            os.kill(pid, signal.SIGTERM)
        except OSError:
            pass
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline and any(Path(f"/proc/{pid}").exists() for pid in orphans):
        time.sleep(0.05)
    for pid in orphans:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
    return orphans


def main(argv: list[str]) -> int:
    folder = Path.cwd().resolve()
    locks = folder / ".snakemake" / "locks"
    if not (locks.is_dir() and any(locks.iterdir())):
        return 0
    if not Path("/proc").is_dir():
        print("unlock_stale: no /proc here; if no reproduction is running, run `snakemake --unlock`")
        return 0
    if snakemake_running_here(folder):
        print("unlock_stale: another Snakemake runs in this folder; its lock is kept")
        return 0
    orphans = stop_orphaned_jobs(folder)
    if orphans:
        print(f"unlock_stale: stopped {len(orphans)} job script(s) a killed Snakemake left running")
    print("unlock_stale: removing the lock a killed reproduction left (no Snakemake runs here)")
    return subprocess.run([argv[0], "--unlock"], stdout=subprocess.DEVNULL).returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
