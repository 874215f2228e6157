"""The layout docs/interface.md#layout describes, as the code has it: no Python
file edits sys.path; the analysis package's modules import one way (no
cycle), from the command line down to the metrics; one module plots
(matplotlib is imported by foilcat_analysis.plots only) and one formats table
numbers (one `fmt`); no module of the tools carries the yacht's reference
length as a constant."""

import ast
import pathlib
import re
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "tools" / "analysis" / "foilcat_analysis"


def tracked(*patterns):
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", *patterns], capture_output=True,
                         text=True, check=True).stdout.split()
    return [ROOT / p for p in out if (ROOT / p).is_file()]


def test_no_file_edits_sys_path():
    bad = []
    for path in tracked("*.py"):
        tree = ast.parse(path.read_text(), str(path))
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr == "path" and \
                    isinstance(node.value, ast.Name) and node.value.id == "sys":
                bad.append(f"{path.relative_to(ROOT)}:{node.lineno}")
            if isinstance(node, ast.Attribute) and node.attr == "addsitedir":
                bad.append(f"{path.relative_to(ROOT)}:{node.lineno}")
    assert not bad, f"sys.path used in {bad}"
    for path in tracked("*.sh"):
        assert "PYTHONPATH" not in path.read_text(), path


def imports():
    """{module: set of the package's modules it imports}, the command line's
    table of commands counted as its imports."""
    graph = {}
    for path in sorted(PACKAGE.glob("*.py")):
        name = path.stem
        deps = set()
        tree = ast.parse(path.read_text(), str(path))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                if node.level == 1 and node.module:
                    deps.add(node.module.split(".")[0])
                elif node.level == 1:
                    deps.update(a.name for a in node.names)
                elif node.module and node.module.startswith("foilcat_analysis."):
                    deps.add(node.module.split(".")[1])
            elif isinstance(node, ast.Import):
                deps.update(a.name.split(".")[1] for a in node.names
                            if a.name.startswith("foilcat_analysis."))
        graph[name] = deps - {name}
    from foilcat_analysis import cli

    graph["cli"] |= {module for module, _, _, _ in cli.COMMANDS.values()}
    return graph


def test_the_package_imports_one_way():
    graph = imports()
    assert set().union(*graph.values()) <= set(graph), "an import of a module that is not there"
    state = {}

    def visit(n, trail):
        if state.get(n) == "done":
            return
        assert state.get(n) != "open", f"import cycle: {' -> '.join(trail + [n])}"
        state[n] = "open"
        for d in sorted(graph[n]):
            visit(d, trail + [n])
        state[n] = "done"

    for n in graph:
        visit(n, [])
    # the bottom: the metrics know nothing of the drivers, plots, tables or studies
    assert graph["metrics"] <= {"imo"}, graph["metrics"]
    assert graph["imo"] <= {"paths"}


def test_one_plotting_module_one_number_format():
    plotting, fmts = [], []
    for path in sorted(PACKAGE.glob("*.py")):
        tree = ast.parse(path.read_text(), str(path))
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                names = [a.name for a in node.names] + [getattr(node, "module", None) or ""]
                if any(n.startswith("matplotlib") for n in names):
                    plotting.append(path.stem)
            if isinstance(node, ast.FunctionDef) and node.name == "fmt":
                fmts.append(path.stem)
            if isinstance(node, ast.Call) and getattr(node.func, "attr", "") == "savefig":
                assert path.stem == "plots", f"{path.name}:{node.lineno} saves a figure"
    assert set(plotting) == {"plots"} and fmts == ["tables"]


def test_no_reference_length_constant():
    """L comes from the FMU (yacht.length); 13.45 m is the default yacht's,
    in its configuration and the tests of that yacht, not in the tools."""
    bad = []
    for path in tracked("tools/*.py", "tools/*.c", "tools/*.h", "tools/*.sh"):
        for k, line in enumerate(path.read_text().splitlines(), 1):
            if re.search(r"\b13\.45\b", line):
                bad.append(f"{path.relative_to(ROOT)}:{k}: {line.strip()}")
    assert not bad, bad
