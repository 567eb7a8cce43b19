"""Command line ``sepipe-run`` (a Hydra app); ``sepipe-collect`` is :func:`sepipe.analysis.catalog.main`.

``sepipe-run`` composes and validates every requested run (all combinations of a ``-m`` sweep) and the
``output`` path before Hydra starts, so a bad value exits with status 2, one line naming the key, and no file.
With ``output=`` given, Hydra's run folder is the working directory and it writes nothing there (no
``outputs/<date>/``), unless ``hydra.run.dir`` is given too.

Interrupts: the runs are computed in a forked worker process; this process only waits for it. SIGINT
(Ctrl-C), SIGTERM or SIGHUP kill the worker at once, whatever it is doing (a compiled integration that does not
return to Python for seconds, or a NetCDF write inside xarray, which can hang on a lock when interrupted),
remove the temporaries it announced (:func:`sepipe.pipeline.files.watch_temporaries`), print one line and exit
with 128 + the signal number (130 for SIGINT). This module imports its heavy modules only once the handlers
are in place; what ``import sepipe`` itself loads (``sepipe/__init__.py``, about 2 s) comes before them.
"""
from __future__ import annotations

import itertools
import os
import signal
import sys
import traceback
from collections.abc import Callable
from pathlib import Path

from . import files
from .paths import check_output, check_run_dirs

SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
INFO_FLAGS = ("help", "hydra_help", "shell_completion")  # Hydra prints something and runs nothing


def _say(text: str) -> None:
    """One line on stderr, unbuffered (safe inside a signal handler, even one that interrupted a print)."""
    try:
        os.write(2, (text.rstrip("\n") + "\n").encode(errors="replace"))
    except OSError:
        pass


def _remove(paths) -> None:
    for p in paths:
        try:
            os.unlink(p)
        except OSError:
            pass


def _interrupted(signum: int) -> str:
    return f"sepipe-run: interrupted ({signal.Signals(signum).name}); no partial output file is left"


def _on_signal(signum, frame) -> None:
    """Handler in this process (before the worker starts, or for runs done in-process): clean up and exit now."""
    _remove(files.active_temporaries())
    _say(_interrupted(signum))
    os._exit(128 + signum)


def _install_handlers() -> dict:
    """Our handler for SIGINT / SIGTERM / SIGHUP, except where the signal is ignored (``nohup``, a background
    job): returns the signals handled."""
    handled = {}
    for sig in SIGNALS:
        if signal.getsignal(sig) is not signal.SIG_IGN:
            handled[sig] = signal.signal(sig, _on_signal)
    return handled


def one_line(exc: BaseException) -> str:
    """A one-line message naming the offending key, from Hydra, OmegaConf or our own ValueError."""
    from .compose import explain

    return explain(exc)


def bad_input() -> tuple[type[BaseException], ...]:
    """The exceptions that mean a bad value (exit 2, one line)."""
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException

    return (ValueError, HydraException, OmegaConfBaseException)


def expand(overrides: list[str]) -> list[list[str]]:
    """Every combination of a sweep (``key=a,b`` or ``range()``), ``hydra.*`` overrides dropped."""
    from hydra.core.override_parser.overrides_parser import OverridesParser

    parsed = OverridesParser.create().parse_overrides(
        [o for o in overrides if not o.lstrip("+~").startswith("hydra")])
    choices = []
    for ov in parsed:
        if ov.is_sweep_override():
            choices.append([f"{ov.get_key_element()}={v}" for v in ov.sweep_string_iterator()])
        else:
            choices.append([ov.input_line])
    return [list(c) for c in itertools.product(*choices)]


def fixed_keys(overrides: list[str]) -> list[str]:
    """The keys of ``overrides`` that are not swept (the same in every job of a ``-m`` sweep)."""
    from hydra.core.override_parser.overrides_parser import OverridesParser

    parsed = OverridesParser.create().parse_overrides(
        [o for o in overrides if not o.lstrip("+~").startswith("hydra")])
    return sorted({ov.key_or_group for ov in parsed if not ov.is_sweep_override()})


def prevalidate(argv: list[str], probe: bool = True) -> list[str]:
    """Compose and validate every run, and check ``output``, before any computation; raises on the first bad one.

    The command line is parsed by Hydra's own argument parser, so ``-cn``/``--config-name`` and the other
    flags are understood as Hydra understands them. Returns the Hydra overrides to append: with ``output=``
    given for a single run and no ``hydra.run.dir``, Hydra's run folder is ``.`` and it saves nothing there.
    """
    from hydra._internal.utils import get_args_parser

    from .compose import compose

    args = get_args_parser().parse_args(argv)
    combos = expand(list(args.overrides))
    outputs, warned = [], []
    for combo in combos:
        cfg = compose(combo, config_name=args.config_name or "config", strict=True)
        if len(combos) > 1 and cfg.output is not None:
            raise ValueError("output: must be null in a sweep (each job writes run.nc in its own directory)")
        check_output(cfg.output, probe=probe)
        outputs.append(cfg.output)
        for note in cfg.ignored:  # from a preset or a case file (compose refuses those the overrides name)
            if note not in warned:
                warned.append(note)
                _say(f"sepipe-run: warning: {note} (recorded in the run's config under 'ignored')")
    check_run_dirs(args.overrides, multirun=args.multirun, probe=probe)
    user_run_dir = any(o.lstrip("+").startswith(("hydra.run.dir=", "hydra.output_subdir=", "hydra/job_logging="))
                       for o in args.overrides)
    if args.multirun:  # name each job's folder by the keys the sweep varies only (conf/config.yaml)
        return [f"hydra.job.config.override_dirname.exclude_keys=[{','.join(fixed_keys(args.overrides))}]"]
    if user_run_dir or len(outputs) != 1 or outputs[0] is None:
        return []
    return ["hydra.run.dir=.", "hydra.output_subdir=null", "hydra/job_logging=stdout"]


def _task(cfg) -> None:
    """The Hydra task: validate, simulate, write (one line and exit 2 on a bad value or an unwritable output)."""
    from hydra.core.hydra_config import HydraConfig

    from . import progress, testhooks
    from .api import simulate
    from .validation import validate

    try:
        validate(cfg)
        check_output(cfg.output, probe=False)
        out = Path(cfg.output) if cfg.output else Path(HydraConfig.get().runtime.output_dir) / "run.nc"
        label = out.stem if cfg.output else out.parent.name  # a multirun's job: its folder, 0, 1, ...
        with progress.from_environment(label, cfg.sim.duration_h) as report, testhooks.run_events():
            ds = simulate(cfg)  # some bad values show only once the model is built (an unstable equilibrium)
            report.stage("writing the NetCDF")
            try:
                path = files.write_netcdf(ds, out)
            except OSError as exc:  # the disk filled up, the folder went away: no file is left either way
                raise ValueError(f"output: cannot write {str(out)!r} ({exc.strerror or exc})") from None
    except bad_input() as exc:
        _say(f"sepipe-run: error: {one_line(exc)}")
        sys.exit(2)
    print(path)


def _hydra_app() -> Callable[[], None]:
    import hydra

    from .compose import conf_dir

    return hydra.main(config_path=str(conf_dir()), config_name="config", version_base="1.3")(_task)


def _exit_code(job: Callable[[], None]) -> int:
    """Run ``job`` and return its exit status (SystemExit's code; 1 and a traceback on an exception)."""
    try:
        job()
        code = 0
    except SystemExit as exc:
        if exc.code is None or isinstance(exc.code, int):
            code = exc.code or 0
        else:
            _say(str(exc.code))
            code = 1
    except BaseException:  # noqa: BLE001 - the worker reports everything, as Python would
        traceback.print_exc()
        code = 1
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    return code


def _die_with_parent(parent: int) -> None:
    """Linux: the worker gets SIGKILL if this process dies (killed with SIGKILL itself); elsewhere nothing."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # died before prctl took effect
        os._exit(128 + signal.SIGKILL)


def supervise(job: Callable[[], None], handled) -> int:
    """Run ``job`` in a forked worker and wait; on SIGINT / SIGTERM / SIGHUP kill it with SIGKILL (it may be in
    compiled code that never returns to Python, or in a lock), remove the temporaries it announced, say so in
    one line and return 128 + the signal number. Otherwise return the worker's exit status.

    Signals stay blocked in this process and are taken synchronously (``sigtimedwait``), between reads of the
    worker's announcements (``+path`` / ``-path``, NUL-separated, on a pipe), so none is lost."""
    sigs = set(handled)
    parent = os.getpid()
    r, w = os.pipe()
    signal.pthread_sigmask(signal.SIG_BLOCK, sigs)
    for stream in (sys.stdout, sys.stderr):
        stream.flush()
    pid = os.fork()
    if pid == 0:  # the worker: the parent takes the interrupts
        os.close(r)
        for sig in sigs:
            signal.signal(sig, signal.SIG_IGN if sig == signal.SIGINT else signal.SIG_DFL)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, sigs)
        _die_with_parent(parent)

        def announce(op: str, tmp: Path) -> None:
            os.write(w, op.encode() + os.fsencode(os.path.abspath(tmp)) + b"\0")

        files.watch_temporaries(announce)
        os._exit(_exit_code(job))
    os.close(w)
    os.set_blocking(r, False)
    temporaries: set[bytes] = set()
    buf = b""

    def read() -> bool:
        """Take the worker's announcements; False once it is gone (end of the pipe)."""
        nonlocal buf
        alive = True
        while True:
            try:
                chunk = os.read(r, 65536)
            except BlockingIOError:
                break
            if not chunk:
                alive = False
                break
            buf += chunk
        *records, buf = buf.split(b"\0")
        for rec in records:
            (temporaries.add if rec[:1] == b"+" else temporaries.discard)(rec[1:])
        return alive

    try:
        while True:
            got = signal.sigtimedwait(sigs, 0.05)
            if got is not None:
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                os.waitpid(pid, 0)
                read()
                _remove(temporaries)
                _say(_interrupted(got.si_signo))
                return 128 + got.si_signo
            if not read():
                break
        status = os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
    finally:
        os.close(r)
    if temporaries:  # the worker died without cleaning up (killed by a signal, out of memory)
        _remove(temporaries)
    if status < 0:
        _say(f"sepipe-run: the run was killed by {signal.Signals(-status).name}; no partial output file is left")
        return 128 - status
    return status


def run() -> None:
    """``sepipe-run [overrides]``: one run, or a sweep with ``-m``."""
    handled = _install_handlers()
    from hydra._internal.utils import get_args_parser

    argv = sys.argv[1:]
    args = get_args_parser().parse_args(argv)  # exits itself on --version or an unknown flag
    if args.help:  # ours: groups, main keys with units and ranges, examples (Hydra's: --hydra-help)
        from .helptext import text

        print(text())
        return
    if any(getattr(args, flag) for flag in INFO_FLAGS):
        _hydra_app()()
        return
    prints_only = bool(args.cfg) or args.info is not None  # --cfg job / --info: validated, nothing computed
    try:
        extra = prevalidate(argv, probe=not prints_only)
    except bad_input() as exc:  # one clear line, exit 2, nothing written
        _say(f"sepipe-run: error: {one_line(exc)}")
        sys.exit(2)
    if prints_only:
        _hydra_app()()
        return
    sys.argv = [sys.argv[0], *argv, *extra]
    app = _hydra_app()
    if not (hasattr(os, "fork") and handled):
        sys.exit(_exit_code(app))
    code = supervise(app, handled)
    for stream in (sys.stdout, sys.stderr):
        stream.flush()
    os._exit(code)  # the worker did the work; tearing down this interpreter's imports would cost ~0.5 s
