"""The evaluation fixtures live in ``safe_teleop_eval``, which the runtime never imports.

Read from the sources (every ``import`` / ``from ... import`` statement, the lazy ones inside
functions included): no module of ``safe_teleop`` outside ``safe_teleop.benchmarks`` (the bench
CLI) imports ``safe_teleop_eval``; no module of either package builds a source-tree path from
``__file__`` with ``parents[N]`` (``safe_teleop.resources`` is the one place that knows the
layouts: the source tree and the install space); and the moved fixtures are gone from the
runtime package.
"""

import ast
from pathlib import Path
from types import ModuleType
from typing import Iterator, Tuple

import safe_teleop
import safe_teleop_eval


def _source_dir(package: ModuleType, marker: str) -> Path:
    """The folder of ``package`` that holds its modules: in a catkin devel space
    ``package.__file__`` is a generated shim beside no module, so the scan would read nothing
    and every test below would pass on an empty list; ``__path__`` also names the sources."""
    for entry in package.__path__:
        if (Path(entry) / marker).is_dir():
            return Path(entry).resolve()
    raise AssertionError("%s: no folder with %s/ in %s" % (package.__name__, marker,
                                                           list(package.__path__)))


RUNTIME = _source_dir(safe_teleop, "benchmarks")
EVAL = _source_dir(safe_teleop_eval, "meshing")


def _imports(path: Path) -> Iterator[Tuple[int, str]]:
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            yield node.lineno, node.module


def test_the_runtime_never_imports_the_evaluation_package():
    offenders = []
    for path in sorted(RUNTIME.rglob("*.py")):
        rel = path.relative_to(RUNTIME)
        if rel.parts[0] == "benchmarks":
            continue
        for line, module in _imports(path):
            if module == "safe_teleop_eval" or module.startswith("safe_teleop_eval."):
                offenders.append("%s:%d %s" % (rel, line, module))
    assert not offenders, offenders


def test_the_scan_sees_the_bench_clis_imports():
    """Positive control: the scan finds the imports the bench CLI does have."""
    found = {module for path in (RUNTIME / "benchmarks").rglob("*.py")
             for _line, module in _imports(path)}
    assert "safe_teleop_eval.meshing" in found and "safe_teleop_eval.parsing" in found, found


def test_no_source_tree_paths_from_file():
    offenders = []
    for root in (RUNTIME, EVAL):
        for path in sorted(root.rglob("*.py")):
            if path == RUNTIME / "resources.py":
                continue
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                if "parents[" in line and not line.lstrip().startswith("#"):
                    offenders.append("%s:%d %s" % (path.name, number, line.strip()))
    assert not offenders, offenders


def test_the_fixtures_left_the_runtime_package():
    for rel in ("parsing/suite.py", "grounding/tiny_models.py", "grounding/synthetic_scene.py",
                "meshing/synthetic.py", "meshing/evalset.py", "meshing/devcases.py",
                "meshing/occludedset.py", "benchmarks/ground_cases.py", "benchmarks/data"):
        assert not (RUNTIME / rel).exists(), rel
    for rel in ("parsing/suite.py", "parsing/calibration.py", "grounding/tiny_models.py",
                "grounding/synthetic_scene.py", "grounding/ground_cases.py",
                "grounding/data/ground_eval.json", "meshing/synthetic.py",
                "meshing/evalset.py", "meshing/devcases.py", "meshing/occludedset.py"):
        assert (EVAL / rel).exists(), rel
