"""Running the freecool command from Python: `run(case, set={...}, out=..., subcommand=...)`
runs one subcommand of the binary and returns the run folder's results. The binary is
$FREECOOL_BINARY, else `freecool` on PATH, else the build tree of the source checkout this
package sits in (build/apps/freecool)."""
import math
import os
import shutil
import subprocess
from pathlib import Path

from .run_folder import load

CASE_SUBCOMMANDS = ("theory", "particles", "hydro", "stability", "compare")
SUBCOMMANDS = CASE_SUBCOMMANDS + ("sweep",)


class RunError(RuntimeError):
    """A freecool run that ended with a nonzero exit status (2: bad input, 1: failed run,
    128 + signal: stopped). `status`, `command`, `stdout` and `stderr` tell what happened."""

    def __init__(self, command, status, stdout, stderr):
        self.command, self.status, self.stdout, self.stderr = command, status, stdout, stderr
        tail = "\n".join((stderr or "").strip().splitlines()[-10:])
        super().__init__("%s exited with status %d%s" % (" ".join(command), status, ":\n" + tail if tail else ""))


def find_binary():
    """The freecool binary: $FREECOOL_BINARY, `freecool` on PATH, or the source checkout's
    build/apps/freecool. Raises FileNotFoundError naming the places looked at."""
    given = os.environ.get("FREECOOL_BINARY")
    if given:
        if not (os.path.isfile(given) and os.access(given, os.X_OK)):
            raise FileNotFoundError("FREECOOL_BINARY=%s is not an executable file" % given)
        return given
    on_path = shutil.which("freecool")
    if on_path:
        return on_path
    checkout = Path(__file__).resolve().parents[2] / "build" / "apps" / "freecool"
    if checkout.is_file() and os.access(checkout, os.X_OK):
        return str(checkout)
    raise FileNotFoundError("no freecool binary: set FREECOOL_BINARY, put freecool on PATH, or build %s" % checkout)


def toml_value(value):
    """A Python value as the TOML text `--set KEY=VALUE` reads."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return '"%s"' % value.replace("\\", "\\\\").replace('"', '\\"')
    if isinstance(value, (list, tuple)):
        return "[%s]" % ", ".join(toml_value(v) for v in value)
    raise TypeError("--set value %r of type %s: allowed are bool, int, float, str and lists of them" % (value, type(value).__name__))


def default_out(case, subcommand, options):
    """The binary's default run folder: runs/<case stem>/ (runs/<stem>-quick/ for a quick sweep)."""
    stem = Path(case).stem
    if stem.endswith(".sweep"):
        stem = stem[: -len(".sweep")]
    if subcommand == "sweep" and "--quick" in options:
        stem += "-quick"
    return Path("runs") / stem


def command_line(case, set=None, out=None, subcommand="compare", options=(), binary=None):
    """The argv `run` executes (see `run`)."""
    if subcommand not in SUBCOMMANDS:
        raise ValueError("subcommand = %r: allowed are %s" % (subcommand, ", ".join(SUBCOMMANDS)))
    if set and subcommand == "sweep":
        raise ValueError("set = %r: a sweep takes no --set (put overrides in the sweep file's `set`)" % (set,))
    options = [str(o) for o in options]
    out = Path(out) if out is not None else default_out(case, subcommand, options)
    argv = [binary or find_binary(), subcommand, str(case), "--out", str(out)]
    for key, value in (set or {}).items():
        argv += ["--set", "%s=%s" % (key, toml_value(value))]
    return argv + options, out


def run(case, set=None, out=None, subcommand="compare", options=(), binary=None, quiet=True, env=None):
    """Runs `freecool SUBCOMMAND CASE --out OUT [--set KEY=VALUE]... [OPTIONS...]` and returns
    load(OUT). `set` maps case keys to Python values (written as TOML), `out` defaults to the
    binary's runs/<case stem>/, `options` are further command-line options (e.g. ["--no-hydro"]).
    With quiet (the default) the run's output is captured and, on failure, part of RunError;
    otherwise it goes to this process's stdout and stderr. Raises RunError on a nonzero exit."""
    argv, out = command_line(case, set, out, subcommand, options, binary)
    environment = dict(os.environ, **(env or {}))
    capture = subprocess.PIPE if quiet else None
    completed = subprocess.run(argv, stdout=capture, stderr=capture, text=True, env=environment)
    if completed.returncode != 0:
        raise RunError(argv, completed.returncode, completed.stdout, completed.stderr)
    return load(out)
