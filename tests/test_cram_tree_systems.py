"""The real CRAM tree's systems, resolved with `--systems $CRAM_ROOT` (skipped when CRAM_ROOT,
the root of a CRAM checkout, is not set)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cram_sfi.loader.asd import system_dependencies
from cram_sfi.loader.model import Resolution
from cram_sfi.loader.paths import Sources, sources
from cram_sfi.loader.systems import SearchDirectory, SystemRegistry, asd_files_below, system_search
from cram_sfi.reader import DEFAULT_FEATURES
from cram_tree import cram_root

FETCH_DELIVER = Path("cram_pr2", "cram_pr2_fetch_deliver_plans",
                     "cram-pr2-fetch-deliver-plans.asd")

FETCH_DELIVER_ORDER = [
    ("roslisp", "substitute"), ("cl-transforms", "missing"), ("cl-transforms-stamped", "missing"),
    ("alexandria", "source"), ("sb-concurrency", "substitute"), ("sb-rt", "substitute"),
    ("sb-queue", "substitute"), ("synchronization-tools", "substitute"),
    ("cram-utilities", "source"), ("cram-prolog", "substitute"), ("trivial-garbage", "substitute"),
    ("cram-designators", "substitute"), ("cl-urdf", "missing"),
    ("cram-robot-interfaces", "source"), ("cl-tf", "substitute"), ("tf2_msgs-msg", "substitute"),
    ("roslisp-utilities", "substitute"), ("cram-designator-specification", "source"),
    ("visualization_msgs-msg", "substitute"), ("cram-tf", "substitute"),
    ("sb-cltl2", "substitute"), ("cram-language", "substitute"),
    ("cram-process-modules", "substitute"), ("cl-store", "missing"),
    ("cram-execution-trace", "substitute"), ("cram-occasions-events", "source"),
    ("cram-executive", "substitute"), ("cram-common-failures", "source"),
    ("cram-plan-occasions-events", "source"), ("cram-object-interfaces", "source"),
    ("cram-mobile-pick-place-plans", "source"), ("cram-projection", "substitute"),
    ("cffi", "substitute"), ("cffi-grovel", "substitute"), ("ros-load-manifest", "substitute"),
    ("split-sequence", "source"), ("cffi-ros-utils", "substitute"), ("cl-bullet", "substitute"),
    ("cl-opengl", "substitute"), ("cl-glu", "substitute"), ("cl-glut", "substitute"),
    ("cl-glx", "substitute"), ("geometry_msgs-msg", "substitute"),
    ("shape_msgs-msg", "substitute"), ("cram-physics-utils", "substitute"),
    ("cl-bullet-vis", "substitute"), ("moveit_msgs-srv", "substitute"),
    ("moveit_msgs-msg", "substitute"), ("sensor_msgs-msg", "substitute"), ("gsll", "substitute"),
    ("cram-math", "source"), ("nav_msgs-msg", "substitute"), ("cram-location-costmap", "source"),
    ("json_prolog_msgs-srv", "substitute"), ("trivial-gray-streams", "missing"),
    ("yason", "source"), ("cram-json-prolog", "substitute"), ("cram-semantic-map-utils", "source"),
    ("cram-bullet-reasoning", "source"), ("cram-pr2-description", "source"),
    ("cram-common-designators", "source"), ("pr2_arm_kinematics-msg", "substitute"),
    ("pr2_arm_kinematics-srv", "substitute"), ("cram-semantic-map", "source"),
    ("cram-pr2-projection", "source"), ("cram-pr2-projection-reasoning", "source"),
    ("giskard_msgs-msg", "substitute"), ("giskard_msgs-srv", "substitute"),
    ("cram-bullet-reasoning-belief-state", "source"),
    ("cram-bullet-reasoning-utilities", "source"), ("cram-robot-pose-gaussian-costmap", "source"),
    ("cram-occupancy-grid-costmap", "source"), ("cram-pr2-environment-manipulation", "source"),
    ("cram-pr2-fetch-deliver-plans", "source"),
]


@pytest.fixture(scope="module")
def root() -> Path:
    return cram_root()


@pytest.fixture(scope="module")
def fetch_deliver(root) -> tuple[Sources, list]:
    diagnostics: list = []
    found = sources([str(root / FETCH_DELIVER)], DEFAULT_FEATURES, diagnostics,
                    system_search([str(root)], []))
    return found, diagnostics


def cram_asd_files(root: Path) -> list[Path]:
    return [asd for asd in asd_files_below(root)
            if "cram_3rdparty" not in asd.relative_to(root).parts]


def test_fetch_and_deliver_resolves_its_systems_in_asdf_order(fetch_deliver):
    found, _diagnostics = fetch_deliver
    assert [(system.name, system.resolution.value) for system in found.systems] == \
        FETCH_DELIVER_ORDER


def test_fetch_and_deliver_misses_only_libraries_outside_the_tree(fetch_deliver):
    """The ROS math libraries, and two that substitutes' own files need (the substitutes'
    dependencies are resolved as the real systems' are)."""
    found, diagnostics = fetch_deliver
    missing = [system.name for system in found.systems
               if system.resolution is Resolution.MISSING]
    assert missing == ["cl-transforms", "cl-transforms-stamped", "cl-urdf", "cl-store",
                       "trivial-gray-streams"]
    assert [d.code for d in diagnostics] == ["missing-system"] * 5


def test_every_system_of_fetch_and_deliver_comes_after_its_dependencies(root, fetch_deliver):
    found, _diagnostics = fetch_deliver
    position = {system.name: index for index, system in enumerate(found.systems)}
    registry = SystemRegistry(DEFAULT_FEATURES, [])
    registry.add_directory(SearchDirectory(root))
    for system in found.systems:
        if system.resolution is Resolution.SOURCE:
            definition = registry.find(system.name)
            for dependency in system_dependencies(definition, DEFAULT_FEATURES, []):
                assert position[dependency.name] < position[system.name]


def test_the_tree_has_81_cram_systems_outside_the_libraries(root):
    registry = SystemRegistry(DEFAULT_FEATURES, [])
    asd_files = cram_asd_files(root)
    names = [definition.name for asd in asd_files for definition in registry.read(asd)]
    assert len(asd_files) == 81 and len(names) == 81


def test_every_asd_of_the_tree_is_read_without_a_problem(root):
    diagnostics: list = []
    registry = SystemRegistry(DEFAULT_FEATURES, diagnostics)
    for asd in asd_files_below(root):
        registry.read(asd)
    assert diagnostics == []

