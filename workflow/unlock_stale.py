"""Remove Snakemake's lock of this workflow folder when no Snakemake process is running in it (`make reproduce`).

A reproduction killed hard (SIGKILL, a closed terminal, a power cut) leaves `.snakemake/locks/` behind, and the
next `snakemake` stops with LockException. This script runs `snakemake --unlock` only when the lock exists and no
live process whose working directory is this folder has "snakemake" in its command line (read from /proc; where
there is no /proc it does nothing and says so). A lock held by a running reproduction is left alone.
Usage: python workflow/unlock_stale.py SNAKEMAKE_EXECUTABLE
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path


def snakemake_running_here(folder: Path) -> bool:
    """Whether a live process with "snakemake" in its command line has ``folder`` as working directory."""
    me = os.getpid()
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit() or int(proc.name) == me:
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            if "snakemake" in cmd and "unlock_stale" not in cmd and Path(os.readlink(proc / "cwd")) == folder:
                return True
        except OSError:  # gone, or not ours to read
            continue
    return False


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
    print("unlock_stale: removing the lock a killed reproduction left (no Snakemake runs here)")
    return subprocess.run([argv[0], "--unlock"], stdout=subprocess.DEVNULL).returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
