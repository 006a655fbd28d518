# The code blocks of README.md and docs/*.md, run as a reader would run them, so the docs cannot
# drift from the program. What a block's language tag (the first word after ```) means here:
#
#   ```sh      run with bash -e, in order, in one scratch directory per document (below);
#              every "build/generator/eomc" is replaced by the eomc under test (EOMC_EXE)
#   ```python  executed in order, in one namespace per document (as cells of a notebook), with the
#              scratch directory as the working directory
#   ```toml file=PATH
#              written to PATH in the scratch directory before the blocks after it run; several
#              blocks with the same PATH are joined, a blank line between, as the file grows
#   ```toml    (no file=) a reference fragment: parsed with tomllib, not run
#   ```cpp source=PATH, ```cmake source=PATH
#              not built here: the repository's file PATH, byte for byte (compared)
#   ```console, ```text, ```cmake, ```cpp
#              not run: commands too slow for CI (the tractor's full simulate, the shuttle's sweep,
#              studies, benchmarks, fuzzing), commands that install or build (apt, scripts/*.sh,
#              cmake --install, cpack, --compile), program output, C++ and CMake (built and run by
#              CTest's install_consumer test; the README's CMake block is compared with
#              examples/consumer/CMakeLists.txt by test_readme.py)
#
# Any other tag, a fence without a tag, or an indented fence (which this test would not see) fails.
# The scratch directory holds copies of models/ and tests/data/, so the blocks name model files
# as they would from the repository root, and every file a block writes stays out of the tree.
# The README's Python block is run by test_readme.py (it needs the tractor module), not here.
import os
import re
import shlex
import shutil
import subprocess
import tomllib

import pytest

# Every document whose blocks are run. docs/scenario-format.md is not in it yet: its author adds
# it once its blocks follow the tags above.
DOCUMENTS = [
    "README.md",
    "docs/tutorial.md",
    "docs/commands.md",
    "docs/model-format.md",
    "docs/scenario-format.md",
    "docs/simulation.md",
    "docs/python-api.md",
    "docs/cpp-api.md",
    "docs/models.md",
    "docs/performance.md",
    "docs/testing.md",
    "docs/large-motion.md",
]
NOT_RUN = {"console", "text", "cmake", "cpp"}
PYTHON_RUN_ELSEWHERE = {"README.md"}  # test_readme.py runs the README's Python block
FENCE = re.compile(r"^```([^\n`]*)\n(.*?)^```[ \t]*$", re.M | re.S)
SH_TIMEOUT = 60  # seconds per sh block; the quarter-car commands take well under one


def blocks(source, document):
    """(line, tag, attributes, body) of every fenced block of the document, in order."""
    text = (source / document).read_text()
    indented = [i + 1 for i, l in enumerate(text.splitlines()) if re.match(r"^\s+```", l)]
    assert not indented, f"{document}: indented fences at lines {indented} (this test reads fences at column 0 only)"
    found = []
    for m in FENCE.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        words = m.group(1).split()
        assert words, f"{document}:{line}: a fence without a language tag (use text for output)"
        attributes = dict(w.split("=", 1) for w in words[1:] if "=" in w)
        found.append((line, words[0], attributes, m.group(2)))
    return found


def scratch_directory(source, tmp_path):
    shutil.copytree(source / "models", tmp_path / "models")
    shutil.copytree(source / "tests" / "data", tmp_path / "tests" / "data")
    return tmp_path


def run_sh(eomc, document, line, body, cwd):
    script = body.replace("build/generator/eomc", shlex.quote(eomc))
    r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", script], cwd=cwd, capture_output=True, text=True,
                       timeout=SH_TIMEOUT)
    assert r.returncode == 0, f"{document}:{line}: exit code {r.returncode}\n{body}\nstdout:\n{r.stdout}\nstderr:\n{r.stderr}"


def run_python(document, line, body, cwd, namespace):
    old = os.getcwd()
    os.chdir(cwd)
    try:
        # Line numbers in a traceback are the document's.
        exec(compile("\n" * line + body, f"{document}", "exec"), namespace)
    finally:
        os.chdir(old)


@pytest.mark.parametrize("document", DOCUMENTS)
def test_code_blocks_run(paths, document, tmp_path):
    cwd = scratch_directory(paths["source"], tmp_path)
    namespace = {}
    written = {}  # file= PATH -> the text so far
    for line, tag, attributes, body in blocks(paths["source"], document):
        if "source" in attributes:
            repository_file = (paths["source"] / attributes["source"]).read_text()
            assert body == repository_file, f"{document}:{line}: the block is not {attributes['source']}"
            continue
        if tag in NOT_RUN:
            continue
        if tag == "toml":
            tomllib.loads(body)  # each block is valid TOML on its own
            if "file" in attributes:
                path = attributes["file"]
                written[path] = written[path] + "\n" + body if path in written else body
                (cwd / path).parent.mkdir(parents=True, exist_ok=True)
                (cwd / path).write_text(written[path])
        elif tag == "sh":
            run_sh(paths["eomc"], document, line, body, cwd)
        elif tag == "python":
            if document not in PYTHON_RUN_ELSEWHERE:
                run_python(document, line, body, cwd, namespace)
        else:
            pytest.fail(f"{document}:{line}: unknown tag {tag!r} (sh, python, toml run; {sorted(NOT_RUN)} are skipped)")


def test_tutorial_builds_the_tested_quarter_car(paths):
    # The model the tutorial writes block by block is tests/data/models/quarter_car.toml, byte for
    # byte: the tutorial explains the file the C++ and Python tests use.
    parts = [b for _, tag, a, b in blocks(paths["source"], "docs/tutorial.md") if tag == "toml" and a.get("file") == "tutorial/quarter_car.toml"]
    assert parts, "docs/tutorial.md writes no tutorial/quarter_car.toml"
    assert "\n".join(parts) == (paths["source"] / "tests" / "data" / "models" / "quarter_car.toml").read_text()


def test_every_document_is_linked_from_the_readme(paths):
    readme = (paths["source"] / "README.md").read_text()
    for document in DOCUMENTS[1:] + ["docs/scenario-format.md"]:
        assert f"]({document})" in readme, f"README.md does not link {document}"
