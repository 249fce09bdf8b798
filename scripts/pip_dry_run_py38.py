"""Check that a requirements file resolves for CPython 3.8 on manylinux x86-64 (ROS Noetic).

Runs ``pip install --dry-run --ignore-installed --only-binary=:all: --python-version 3.8
--implementation cp --platform manylinux...x86_64 --target DIR -r FILE`` and prints one JSON
line: ``{"ok", "seconds", "packages", "skipped", "reason"}``.

pip evaluates environment markers (``; python_version < "3.9"``, in the file and in every
dependency's metadata) against the interpreter that runs it, not against ``--python-version``;
so pip runs here with packaging's ``default_environment()`` answering for CPython 3.8 on Linux
x86-64 (the only change: the resolver, the index and the wheel tags are pip's own).

Only PyPI (or the ``index-url`` of the pip configuration) is asked: ``find-links`` and
``extra-index-url`` of local configurations are ignored. Exit status: 0 resolved, 1 did not
resolve (or timed out), 3 PyPI unreachable (the caller may treat that as skipped).

    python scripts/pip_dry_run_py38.py requirements-noetic.txt [--timeout 300]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import List, Optional

# Ubuntu 20.04 has glibc 2.31: every manylinux tag up to 2_31 installs there.
PLATFORMS = ["manylinux2014_x86_64", "manylinux_2_17_x86_64", "manylinux_2_24_x86_64",
             "manylinux_2_27_x86_64", "manylinux_2_28_x86_64", "manylinux_2_31_x86_64",
             "manylinux2010_x86_64", "manylinux1_x86_64"]
TARGET_ENV = {
    "python_version": "3.8", "python_full_version": "3.8.10", "implementation_name": "cpython",
    "implementation_version": "3.8.10", "platform_python_implementation": "CPython",
    "sys_platform": "linux", "platform_system": "Linux", "platform_machine": "x86_64",
    "os_name": "posix",
}
# pip, with markers evaluated for the target environment (argv[1], JSON) instead of this one.
PIP_FOR_38 = """
import json, sys
import pip._vendor.packaging.markers as markers
target = json.loads(sys.argv.pop(1))
own = markers.default_environment
markers.default_environment = lambda: dict(own(), **target)
from pip._internal.cli.main import main
sys.exit(main())
"""
NETWORK_ERRORS = ("NewConnectionError", "Max retries exceeded", "Temporary failure in name",
                  "Network is unreachable", "Could not fetch URL", "ProxyError")


def _pip_config(key: str) -> str:
    proc = subprocess.run([sys.executable, "-m", "pip", "config", "get", key],
                          stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                          universal_newlines=True)
    return proc.stdout.strip() if proc.returncode == 0 else ""


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("requirements", type=Path)
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds (default 300)")
    args = parser.parse_args(argv)

    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-c", PIP_FOR_38, json.dumps(TARGET_ENV), "install",
               "--dry-run", "--ignore-installed",
               "--disable-pip-version-check", "--only-binary=:all:", "--python-version", "3.8",
               "--implementation", "cp", "--target", str(Path(tmp) / "target"),
               "-r", str(args.requirements)]
        for platform in PLATFORMS:
            cmd += ["--platform", platform]
        cert, index = _pip_config("global.cert"), _pip_config("global.index-url")
        if cert:
            cmd += ["--cert", cert]
        if index:
            cmd += ["--index-url", index]
        env = dict(os.environ, PIP_CONFIG_FILE=os.devnull)
        for key in ("PIP_FIND_LINKS", "PIP_EXTRA_INDEX_URL", "PIP_NO_INDEX"):
            env.pop(key, None)
        start = time.monotonic()
        try:
            proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  universal_newlines=True, timeout=args.timeout, env=env)
            output, rc = proc.stdout, proc.returncode
        except subprocess.TimeoutExpired as exc:
            output = exc.output if isinstance(exc.output, str) else ""
            rc = None
        seconds = round(time.monotonic() - start, 1)
    skipped = [line.split(":", 1)[0][len("Ignoring "):] for line in output.splitlines()
               if line.startswith("Ignoring ")]
    would = [line for line in output.splitlines() if line.startswith("Would install")]
    packages = would[-1].split()[2:] if would else []
    result = {"ok": rc == 0 and bool(packages), "seconds": seconds, "requirements":
              str(args.requirements), "interpreter": "python %d.%d with markers for 3.8"
              % sys.version_info[:2],
              "packages": len(packages), "skipped": skipped, "reason": ""}
    status = 0
    if rc is None:
        result["reason"] = "pip did not finish within %.0f s (backtracking?)" % args.timeout
        status = 1
    elif not result["ok"]:
        errors = [line for line in output.splitlines() if line.startswith("ERROR")]
        if any(key in output for key in NETWORK_ERRORS) and not would:
            result["reason"] = "PyPI unreachable"
            status = 3
        else:
            result["reason"] = " | ".join(errors[-3:])[:2000] or output[-2000:]
            status = 1
    result["resolved"] = packages
    print(json.dumps(result))
    return status


if __name__ == "__main__":
    sys.exit(main())
