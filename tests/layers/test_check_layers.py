"""check_layers.py can fail: tiny synthetic trees, one good and several with one bad include each."""
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_layers  # noqa: E402

DOC = """# Architecture

## Layers

| area | folder | what it holds | may use |
|---|---|---|---|
| `base` | `include/trispace/base/`, `src/base/` | errors | — |
| `model` | `include/trispace/model/`, `src/model/` | the model | `base` |
| `sim` | `include/trispace/sim/`, `src/sim/` | the plant | `base` … `model` |
| `apps` | `apps/` | the CLI | `base` … `sim`, `ros`, `mpi` |
| `ros` (adapter) | `robots/ros/` | ROS | `base` … `sim` |
| `mpi` (adapter) | `mpi/` | ranks | `base` … `sim` |

| external header | only in |
|---|---|
| `ros/` | `ros` |
| `mpi.h` | `mpi` |

## Next section

| area | folder | what it holds | may use |
|---|---|---|---|
| `ignored` | `nowhere/` | not the Layers section | — |
"""

GOOD = {
    "include/trispace/base/errors.hpp": "#pragma once\n#include <stdexcept>\n",
    "src/base/errors.cpp": '#include "trispace/base/errors.hpp"\n',
    "include/trispace/model/model.hpp": '#pragma once\n#include "trispace/base/errors.hpp"\n',
    "src/model/detail.hpp": "#pragma once\n",
    "src/model/model.cpp": '#include "trispace/model/model.hpp"\n#include "detail.hpp"\n',
    "include/trispace/sim/plant.hpp": '#pragma once\n  #  include <trispace/model/model.hpp>\n',
    "src/sim/plant.cpp": '#include "trispace/sim/plant.hpp"\n#include "trispace/base/errors.hpp"\n',
    "robots/ros/include/trispace/ros/ros_robot.hpp": '#pragma once\n#include "trispace/sim/plant.hpp"\n',
    "robots/ros/src/ros_robot.cpp": '#include "trispace/ros/ros_robot.hpp"\n#include <ros/ros.h>\n',
    "mpi/cluster.hpp": '#pragma once\n#include "trispace/model/model.hpp"\n',
    "mpi/cluster_mpi.cpp": '#include "cluster.hpp"\n#include <mpi.h>\n',
    "apps/trispace/main.cpp": ('#include "cluster.hpp"\n#include "trispace/ros/ros_robot.hpp"\n'
                               '#include "trispace/sim/plant.hpp"\n'),
}


def make_tree(root, files, doc=DOC):
    for path, text in files.items():
        full = root / path
        full.parent.mkdir(parents=True, exist_ok=True)
        full.write_text(text)
    (root / "docs").mkdir(exist_ok=True)
    (root / "docs" / "architecture.md").write_text(doc)
    return root


def run(root, capsys):
    status = check_layers.main(["--root", str(root)])
    out = capsys.readouterr()
    return status, out.out.splitlines(), out.err


def test_good_tree_passes(tmp_path, capsys):
    status, lines, _ = run(make_tree(tmp_path, GOOD), capsys)
    assert status == 0, lines
    assert lines == ["check_layers: 14 project includes in 12 files against the layers of docs/architecture.md: 0 violations"]


def bad_tree(tmp_path, path, text):
    return make_tree(tmp_path, {**GOOD, path: GOOD.get(path, "") + text})


def test_include_of_a_higher_area_is_caught(tmp_path, capsys):
    root = bad_tree(tmp_path, "src/model/model.cpp", '#include "trispace/sim/plant.hpp"\n')
    status, lines, _ = run(root, capsys)
    assert status == 1
    assert lines[0] == ('src/model/model.cpp:3: includes "trispace/sim/plant.hpp" (include/trispace/sim/plant.hpp): '
                        "model (layer 2) -> sim (layer 3): an area uses only the areas below it, never one above; "
                        "model may use: base")
    assert lines[-1].endswith(": 1 violation")


def test_core_including_an_adapter_is_caught(tmp_path, capsys):
    root = bad_tree(tmp_path, "include/trispace/sim/plant.hpp", '#include "trispace/ros/ros_robot.hpp"\n')
    status, lines, _ = run(root, capsys)
    assert status == 1
    assert lines[0].startswith('include/trispace/sim/plant.hpp:3: includes "trispace/ros/ros_robot.hpp"')
    assert "sim (layer 3) -> ros (adapter): the core never includes an adapter" in lines[0]


def test_private_adapter_header_from_the_core_is_caught(tmp_path, capsys):
    root = bad_tree(tmp_path, "src/sim/plant.cpp", '#include "cluster.hpp"\n')
    status, lines, _ = run(root, capsys)
    assert status == 1
    assert lines[0].startswith('src/sim/plant.cpp:3: includes "cluster.hpp" (mpi/cluster.hpp): sim (layer 3) -> mpi')


def test_adapter_system_header_outside_its_adapter_is_caught(tmp_path, capsys):
    root = bad_tree(tmp_path, "src/base/errors.cpp", "#include <ros/time.h>\n")
    status, lines, _ = run(root, capsys)
    assert status == 1
    assert lines[0] == ("src/base/errors.cpp:2: includes <ros/time.h>: base -> ros's system header: "
                        "only the ros adapter includes ros/")


def test_an_adapter_may_not_use_another_unless_listed(tmp_path, capsys):
    root = bad_tree(tmp_path, "mpi/cluster_mpi.cpp", '#include "trispace/ros/ros_robot.hpp"\n')
    status, lines, _ = run(root, capsys)
    assert status == 1
    assert "mpi (adapter) -> ros (adapter): not in its row's 'may use'" in lines[0]


def test_missing_header_and_unowned_file_are_caught(tmp_path, capsys):
    files = {**GOOD, "src/model/model.cpp": GOOD["src/model/model.cpp"] + '#include "trispace/model/gone.hpp"\n',
             "src/newarea/new.cpp": '#include "trispace/base/errors.hpp"\n'}
    status, lines, _ = run(make_tree(tmp_path, files), capsys)
    assert status == 1
    assert lines[0] == "src/newarea/new.cpp: belongs to no area of the table (a new area needs a row in docs/architecture.md)"
    assert lines[1].startswith('src/model/model.cpp:3: includes "trispace/model/gone.hpp": no such header')


def test_a_folder_that_does_not_exist_is_caught(tmp_path, capsys):
    files = {p: t for p, t in GOOD.items() if not p.startswith("mpi/")}
    files["apps/trispace/main.cpp"] = '#include "trispace/sim/plant.hpp"\n'
    status, lines, _ = run(make_tree(tmp_path, files), capsys)
    assert status == 1
    assert lines[0] == "docs/architecture.md: area mpi: folder mpi/ does not exist"


@pytest.mark.parametrize("row, message", [
    ("| `io` | `src/io/` | io | `base` … `nothing` |", "'may use' names nothing, which is no area"),
    ("| `io` | `src/io/` | io | `sim` … `base` |", "range sim … base runs backwards"),
    ("| io | `src/io/` | io | `base` |", "the area cell needs one name in backticks"),
    ("| `io` | `src/io/` | io |", "3 cells, the header has 4"),
])
def test_a_table_it_cannot_read_is_an_error(tmp_path, capsys, row, message):
    doc = DOC.replace("| `apps` |", row + "\n| `apps` |", 1)
    status, lines, err = run(make_tree(tmp_path, GOOD, doc), capsys)
    assert status == 2
    assert message in err
