"""The interpreter the binary runs Python with is configurable: $FREECOOL_PYTHON (a path, or a
name looked up on PATH) is what the report scripts and `freecool export` run with; one that
is not an executable is bad input (status 2) naming the variable and its value."""
import os
import stat
import subprocess
import sys

import freecool


def wrapper(folder, name="logging-python"):
    """An interpreter that notes its arguments in folder/calls.txt, then runs this Python."""
    log = folder / "calls.txt"
    script = folder / name
    script.write_text('#!/bin/sh\necho "$@" >> %s\nexec %s "$@"\n' % (log, sys.executable))
    script.chmod(script.stat().st_mode | stat.S_IXUSR)
    return script, log


def test_the_report_and_the_export_run_with_freecool_python(tiny_case, tmp_path):
    script, log = wrapper(tmp_path)
    environment = dict(os.environ, FREECOOL_PYTHON=str(script))
    run = tmp_path / "run"
    done = subprocess.run([freecool.find_binary(), "compare", str(tiny_case), "--out", str(run), "--no-hydro",
                           "--no-stability", "--set", "run.stop_tau=0.1"], capture_output=True, text=True, env=environment)
    assert done.returncode == 0, done.stdout + done.stderr
    assert (run / "report" / "index.html").is_file()
    done = subprocess.run([freecool.find_binary(), "export", "--gsd", str(run)], capture_output=True, text=True, env=environment)
    assert done.returncode == 0, done.stderr
    calls = log.read_text().splitlines()
    assert calls[0].split()[0].endswith("make_report.py") and calls[0].split()[1] == str(run)
    assert calls[1] == "-m freecool export --gsd %s" % run


def test_a_name_is_looked_up_on_path(particles_run, tmp_path):
    script, log = wrapper(tmp_path, "my-python3")
    environment = dict(os.environ, FREECOOL_PYTHON="my-python3", PATH="%s:%s" % (tmp_path, os.environ["PATH"]))
    done = subprocess.run([freecool.find_binary(), "export", "--gsd", str(particles_run.directory), "--output",
                           str(tmp_path / "t.gsd")], capture_output=True, text=True, env=environment)
    assert done.returncode == 0, done.stderr
    assert log.read_text().startswith("-m freecool export")


def test_a_missing_interpreter_is_bad_input(particles_run, tmp_path):
    environment = dict(os.environ, FREECOOL_PYTHON=str(tmp_path / "no-python"))
    done = subprocess.run([freecool.find_binary(), "export", "--gsd", str(particles_run.directory)],
                          capture_output=True, text=True, env=environment)
    assert done.returncode == 2
    assert "FREECOOL_PYTHON" in done.stderr and str(tmp_path / "no-python") in done.stderr
    assert "not an executable file" in done.stderr
