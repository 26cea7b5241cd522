"""`cmake --install` into a temporary prefix: the binary, the report scripts and the Python
package land there; the package imports from the prefix with PYTHONPATH; the installed
binary runs the installed report scripts over the installed package; the pyproject builds a
wheel of the same version; CITATION.cff is valid YAML with the reference study."""
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
import yaml

import freecool
from conftest import BUILD_DIR, SOURCE_DIR

PYTHON_DIR = Path("lib/python3/dist-packages")


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    prefix = tmp_path_factory.mktemp("prefix")
    cmake = os.environ.get("FREECOOL_CMAKE", "cmake")
    done = subprocess.run([cmake, "--install", str(BUILD_DIR), "--prefix", str(prefix)], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return prefix


def clean_environment(**extra):
    """This environment without the source tree's package or binary: only what the prefix gives."""
    environment = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "FREECOOL_BINARY", "FREECOOL_REPORT_DIR")}
    environment.update(extra)
    return environment


def test_install_puts_binary_scripts_package_and_citation_under_the_prefix(prefix):
    assert os.access(prefix / "bin" / "freecool", os.X_OK)
    for script in ("make_report.py", "phase_diagram.py", "report_common.py", "classification_robustness.py"):
        assert (prefix / "share" / "freecool" / "report" / script).is_file()
    package = prefix / PYTHON_DIR / "freecool"
    assert sorted(p.name for p in package.glob("*.py")) == sorted(p.name for p in (SOURCE_DIR / "python" / "freecool").glob("*.py"))
    for document in ("README.md", "CITATION.cff", "LICENSE", "docs/python.md", "docs/interface.md"):
        assert (prefix / "share" / "doc" / "freecool" / document).is_file(), document


def test_the_installed_package_imports_with_pythonpath(prefix, compare_run, tmp_path):
    code = ("import freecool; r = freecool.load(%r); print(freecool.__file__); "
            "print(r.comparison.final_state, r.particles.timeseries['granular_temperature'][0])" % str(compare_run.directory))
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path,
                          env=clean_environment(PYTHONPATH=str(prefix / PYTHON_DIR)))
    assert done.returncode == 0, done.stderr
    location, summary = done.stdout.splitlines()
    assert Path(location).resolve().is_relative_to(prefix.resolve())
    assert summary.split()[0] == compare_run.comparison.final_state


def test_the_installed_binary_runs_the_installed_report_over_the_installed_package(prefix, tiny_case, tmp_path):
    # The installed report script, replaced by one that says where it runs and what it imports.
    marker = tmp_path / "marker.txt"
    script = prefix / "share" / "freecool" / "report" / "make_report.py"
    original = script.read_text()
    script.write_text("import sys, freecool\nopen(%r, 'w').write(__file__ + '\\n' + freecool.__file__)\n" % str(marker))
    try:
        done = subprocess.run([str(prefix / "bin" / "freecool"), "compare", str(tiny_case), "--out", str(tmp_path / "run"),
                               "--no-hydro", "--no-stability", "--set", "run.stop_tau=0.1"],
                              capture_output=True, text=True, cwd=tmp_path, env=clean_environment())
    finally:
        script.write_text(original)
    assert done.returncode == 0, done.stdout + done.stderr
    script_path, package_path = marker.read_text().splitlines()
    assert Path(script_path).resolve() == script.resolve()
    assert Path(package_path).resolve().is_relative_to((prefix / PYTHON_DIR).resolve())


def test_the_installed_binary_exports_gsd(prefix, particles_run, tmp_path):
    output = tmp_path / "installed.gsd"
    done = subprocess.run([str(prefix / "bin" / "freecool"), "export", "--gsd", str(particles_run.directory), "--output", str(output)],
                          capture_output=True, text=True, cwd=tmp_path, env=clean_environment())
    assert done.returncode == 0, done.stderr
    assert output.stat().st_size > 0


def binary_version():
    done = subprocess.run([freecool.find_binary(), "--version"], capture_output=True, text=True, check=True)
    return done.stdout.split()[-1]


def test_the_package_version_is_the_binarys_and_the_wheel_builds(tmp_path):
    assert freecool.__version__ == binary_version()
    # setuptools' PEP 517 backend builds in the source folder: a copy keeps the checkout clean
    copy = tmp_path / "source"
    shutil.copytree(SOURCE_DIR / "python", copy, ignore=shutil.ignore_patterns("__pycache__", "build", "*.egg-info"))
    code = "from setuptools import build_meta; print(build_meta.build_wheel(%r))" % str(tmp_path)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=copy)
    assert done.returncode == 0, done.stderr
    wheel = tmp_path / done.stdout.split()[-1]
    assert wheel.name == "freecool-%s-py3-none-any.whl" % freecool.__version__
    names = zipfile.ZipFile(wheel).namelist()
    assert "freecool/__init__.py" in names and "freecool/gsd_export.py" in names


def test_citation_cites_the_reference_study_and_freecool():
    citation = yaml.safe_load((SOURCE_DIR / "CITATION.cff").read_text())
    assert citation["cff-version"] == "1.2.0"
    assert citation["version"] == binary_version()
    assert citation["license"] == "GPL-3.0-or-later"
    assert citation["title"].startswith("freecool") and citation["authors"]
    study = citation["preferred-citation"]
    assert study["title"] == "Free Cooling Phase-Diagram of Hard-Spheres with Short- and Long-Range Interactions"
    assert [a["family-names"] for a in study["authors"]] == ["Gonzalez", "Thornton", "Luding"]
