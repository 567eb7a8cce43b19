"""A throw-away single-node SLURM: Debian's slurm-wlm and munge, started as root, everything in one folder.

``SingleNodeSlurm(folder).start()`` writes a munge key, a ``slurm.conf`` naming this host with the CPUs and memory
``slurmd -C`` reports and one partition, and starts ``munged``, ``slurmctld`` and ``slurmd`` in the foreground as
children of this process (so they also die with it: PR_SET_PDEATHSIG). Every path (key, munge socket, state,
spool, pid files, logs) is inside the folder and the two SLURM ports are free ones, so a SLURM or munge already
installed on the machine is neither used nor disturbed. No accounting (``accounting_storage/none``, no slurmdbd):
``sacct`` answers "Slurm accounting storage is disabled", as on a small cluster without job accounting.

The jobs find the configuration through ``SLURM_CONF`` (a real cluster's is in /etc/slurm or served by slurmctld,
"configless"). Snakemake's jobstep executor (snakemake-executor-plugin-slurm-jobstep 0.6) removes every
``SLURM_*`` variable but the job's identity before the ``srun`` that runs the job's command, so the folder's
``bin/srun`` (first on the cluster's PATH, which sbatch passes on to the jobs) sets ``SLURM_CONF`` again and execs
the real ``srun``: it stands in for a slurm.conf in /etc/slurm, which a test must not write.

``stop()`` cancels the cluster's jobs, stops the three daemons (SIGTERM, then SIGKILL), kills what is left of the
jobs (processes whose environment names this cluster's ``SLURM_CONF``: slurmstepd and the job's commands) and
returns what still runs (nothing, normally). ``start()`` raises ``SlurmStartError`` with the daemons' log tails
when the cluster is not up within its timeout.
"""
from __future__ import annotations

import ctypes
import os
import shutil
import signal
import socket
import subprocess
import time
from pathlib import Path

# the daemons, and the programs Snakemake's SLURM executor and the jobs call
BINARIES = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scontrol", "scancel", "srun")
PACKAGES = "slurm-wlm munge"
_SEARCH_PATH = os.pathsep.join([os.environ.get("PATH", ""), "/usr/sbin", "/sbin", "/usr/bin"])


class SlurmStartError(RuntimeError):
    """The cluster could not be started; the message says why, with the daemons' log tails."""


def which(name: str) -> str | None:
    """``name`` on PATH, or in /usr/sbin (where Debian puts the daemons, often not on a user's PATH)."""
    return shutil.which(name, path=_SEARCH_PATH)


def die_with_parent():
    """In the child before exec: receive SIGKILL when the parent (the test process) dies."""
    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG = 1


def _free_ports(n: int) -> list[int]:
    """``n`` distinct TCP ports free right now (held open together while they are chosen)."""
    sockets = [socket.socket() for _ in range(n)]
    try:
        for s in sockets:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in sockets]
    finally:
        for s in sockets:
            s.close()


def tail(path: Path, lines: int = 15) -> str:
    """The last lines of a log file, or why there are none."""
    try:
        text = path.read_text(errors="replace").splitlines()
    except OSError as err:
        return f"    ({path}: {err.strerror})"
    return "\n".join(f"    {line}" for line in text[-lines:]) or f"    ({path} is empty)"


class SingleNodeSlurm:
    """One node (this host), one partition, no accounting; see the module's docstring."""

    def __init__(self, folder: Path, partition: str = "sepipe", min_job_age_s: int = 300):
        self.folder = Path(folder)
        self.partition = partition
        self.min_job_age_s = min_job_age_s  # slurmctld's default: how long squeue still shows a finished job
        self.conf = self.folder / "slurm.conf"
        self.munge_socket = self.folder / "munge" / "munge.socket"
        self.logs = {name: self.folder / f"{name}.log" for name in ("munged", "slurmctld", "slurmd")}
        self.bin = self.folder / "bin"  # the srun that finds this cluster (see the module's docstring)
        self.env = dict(os.environ, SLURM_CONF=str(self.conf), PATH=os.pathsep.join([str(self.bin), _SEARCH_PATH]))
        self.node: dict[str, str] = {}
        self._daemons: dict[str, subprocess.Popen] = {}

    # -- start ---------------------------------------------------------------------------------------------------
    def start(self, timeout_s: float = 90) -> "SingleNodeSlurm":
        missing = [b for b in BINARIES if which(b) is None]
        if missing:
            raise SlurmStartError(f"SLURM cannot start: {', '.join(missing)} not found. `make test-slurm` installs "
                                  f"Debian's packages ({PACKAGES}) when they are missing.")
        if os.geteuid() != 0:
            raise SlurmStartError("SLURM cannot start: the throw-away cluster runs its daemons and jobs as root "
                                  "(SlurmUser=root); run the test as root.")
        # munged wants its socket's folder and every parent searchable by all (tempfile.mkdtemp is 0700)
        for path in [self.folder, *self.folder.parents]:
            if path.stat().st_mode & 0o001 == 0:
                raise SlurmStartError(f"SLURM cannot start: munged needs {path} searchable by all (chmod o+x)")
        for sub in ("munge", "state", "spool", "bin"):
            (self.folder / sub).mkdir(mode=0o755, parents=True, exist_ok=True)
        srun = self.bin / "srun"
        srun.write_text(f'#!/bin/sh\nSLURM_CONF="{self.conf}" exec "{which("srun")}" "$@"\n')
        srun.chmod(0o755)
        self.node = self._probe_node()
        self._start_munged(deadline=time.monotonic() + 15)
        self.conf.write_text(self._slurm_conf())
        self._spawn("slurmctld", [which("slurmctld"), "-D", "-f", str(self.conf)])
        self._spawn("slurmd", [which("slurmd"), "-D", "-f", str(self.conf)])
        self._wait_until_idle(timeout_s)
        return self

    def _probe_node(self) -> dict[str, str]:
        """The node's name, CPUs, sockets, cores, threads and memory as ``slurmd -C`` reports them."""
        out = self._run([which("slurmd"), "-C"], "slurmd -C")
        fields = dict(item.split("=", 1) for item in out.splitlines()[0].split() if "=" in item)
        if "NodeName" not in fields or "CPUs" not in fields:
            raise SlurmStartError(f"SLURM cannot start: unexpected `slurmd -C` output:\n{out}")
        return fields

    def _start_munged(self, deadline: float) -> None:
        key = self.folder / "munge" / "munge.key"
        key.write_bytes(os.urandom(1024))  # the cluster's own key, readable by its owner only (munged checks)
        key.chmod(0o600)
        m = self.folder / "munge"
        self._spawn("munged", [which("munged"), "--foreground", f"--key-file={key}", f"--socket={self.munge_socket}",
                               f"--pid-file={m / 'munged.pid'}", f"--seed-file={m / 'munged.seed'}",
                               f"--log-file={self.logs['munged']}"])
        while not self.munge_socket.exists():
            if self._daemons["munged"].poll() is not None or time.monotonic() > deadline:
                raise SlurmStartError(self._failure("munged did not start"))
            time.sleep(0.1)

    def _slurm_conf(self) -> str:
        n, f = self.node, self.folder
        ctld_port, slurmd_port = _free_ports(2)
        hardware = " ".join(f"{k}={n[k]}" for k in ("CPUs", "Boards", "SocketsPerBoard", "CoresPerSocket",
                                                       "ThreadsPerCore", "RealMemory") if k in n)
        return "\n".join([
            "# throw-away single-node SLURM of tests/slurm/single_node.py (removed with its folder)",
            "ClusterName=sepipetest",
            f"SlurmctldHost={n['NodeName']}(127.0.0.1)",
            "SlurmUser=root",
            "SlurmdUser=root",
            f"SlurmctldPort={ctld_port}",
            f"SlurmdPort={slurmd_port}",
            "AuthType=auth/munge",
            "CredType=cred/munge",
            f"AuthInfo=socket={self.munge_socket}",
            f"StateSaveLocation={f / 'state'}",
            f"SlurmdSpoolDir={f / 'spool'}",
            f"SlurmctldPidFile={f / 'slurmctld.pid'}",
            f"SlurmdPidFile={f / 'slurmd.pid'}",
            f"SlurmctldLogFile={self.logs['slurmctld']}",
            f"SlurmdLogFile={self.logs['slurmd']}",
            "ProctrackType=proctrack/linuxproc",  # no cgroups needed
            "TaskPlugin=task/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_Core_Memory",  # CPUs and memory are consumed by jobs, as on a real cluster
            "MpiDefault=none",
            "SchedulerType=sched/backfill",
            "ReturnToService=2",
            # no job accounting: no slurmdbd, sacct refuses
            "AccountingStorageType=accounting_storage/none",
            "JobAcctGatherType=jobacct_gather/none",
            "JobCompType=jobcomp/none",
            f"MinJobAge={self.min_job_age_s}",
            "KillWait=5",
            f"NodeName={n['NodeName']} NodeAddr=127.0.0.1 {hardware} State=UNKNOWN",
            # not the default partition: a job must name it (as a cluster user sets their partition)
            f"PartitionName={self.partition} Nodes={n['NodeName']} Default=NO MaxTime=INFINITE State=UP",
            "",
        ])

    def _spawn(self, name: str, argv: list[str]) -> None:
        out = open(self.folder / f"{name}.out", "wb")
        try:
            self._daemons[name] = subprocess.Popen(argv, env=self.env, stdout=out, stderr=subprocess.STDOUT,
                                                   stdin=subprocess.DEVNULL, preexec_fn=die_with_parent)
        finally:
            out.close()

    def _wait_until_idle(self, timeout_s: float) -> None:
        deadline = time.monotonic() + timeout_s
        state = ""
        while time.monotonic() < deadline:
            for name, proc in self._daemons.items():
                if proc.poll() is not None:
                    raise SlurmStartError(self._failure(f"{name} exited with status {proc.returncode}"))
            probe = subprocess.run([which("sinfo"), "-h", "-N", "-p", self.partition, "-o", "%T"], env=self.env,
                                   capture_output=True, text=True, timeout=30)
            state = (probe.stdout or probe.stderr).strip()
            if probe.returncode == 0 and state == "idle":
                return
            time.sleep(0.5)
        raise SlurmStartError(self._failure(f"the node is not idle after {timeout_s:.0f} s (sinfo: {state!r})"))

    def _run(self, argv: list[str], what: str) -> str:
        done = subprocess.run(argv, env=self.env, capture_output=True, text=True, timeout=60)
        if done.returncode != 0:
            raise SlurmStartError(f"SLURM cannot start: `{what}` failed ({done.returncode}): {done.stderr.strip()}")
        return done.stdout

    def _failure(self, what: str) -> str:
        return f"SLURM cannot start: {what}.\n{self.log_tails()}"

    def log_tails(self, lines: int = 15) -> str:
        """The last lines of the daemons' logs (or of their output, when a log is empty), for failure messages."""
        parts = []
        for name, log in self.logs.items():
            out = self.folder / f"{name}.out"  # what a daemon printed before it had its log (the same after)
            shown = log if log.exists() and log.stat().st_size else out
            parts.append(f"  {shown}:\n{tail(shown, lines)}")
        return "\n".join(parts)

    # -- stop ----------------------------------------------------------------------------------------------------
    def stop(self, timeout_s: float = 30) -> list[str]:
        """Cancel the jobs, stop the daemons, kill the jobs' leftovers; what still runs afterwards (normally [])."""
        if self._daemons.get("slurmctld") and self._daemons["slurmctld"].poll() is None:
            subprocess.run([which("scancel"), "--full", "--partition", self.partition], env=self.env,
                           capture_output=True, timeout=30)
            deadline = time.monotonic() + timeout_s
            while time.monotonic() < deadline:
                queue = subprocess.run([which("squeue"), "-h", "-o", "%i"], env=self.env, capture_output=True,
                                       text=True, timeout=30)
                if queue.returncode != 0 or not queue.stdout.strip():
                    break
                time.sleep(0.5)
        for name in ("slurmd", "slurmctld", "munged"):  # the reverse of the start
            proc = self._daemons.pop(name, None)
            if proc is None or proc.poll() is not None:
                continue
            proc.terminate()
            try:
                proc.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=timeout_s)
        for pid in self.leftovers():
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + 10.0  # SIGKILL is asynchronous: wait until they are gone, not a fixed time
        while self.leftovers() and time.monotonic() < deadline:
            time.sleep(0.05)
        return [f"{pid} {_cmdline(pid)}" for pid in self.leftovers()]

    def leftovers(self) -> list[int]:
        """Processes other than this one whose environment names this cluster's slurm.conf: the jobs' slurmstepd
        and commands (every process of the cluster and its jobs gets SLURM_CONF from ``self.env``)."""
        mark = f"SLURM_CONF={self.conf}".encode()
        found = []
        for entry in Path("/proc").iterdir():
            if not entry.name.isdigit() or int(entry.name) == os.getpid():
                continue
            try:
                environ = (entry / "environ").read_bytes().split(b"\0")
            except OSError:
                continue
            if mark in environ:
                found.append(int(entry.name))
        return found


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace").strip()
    except OSError:
        return "(gone)"
