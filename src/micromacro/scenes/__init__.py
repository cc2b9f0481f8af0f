"""The registered scenes (:data:`SCENES`, name -> :class:`micromacro.scenes.base.Scene`) and what the
workflow reads from them: every declared stage, and the figures and tables of the enabled scenes.

Adding a scene: its package with its ``SPEC``, a config section with its schema, and one entry here.
"""
from .inertial_shear import SPEC as INERTIAL_SHEAR
from .plane_shear import SPEC as PLANE_SHEAR
from .polygon_shear import SPEC as POLYGON_SHEAR
from .rheometer import SPEC as RHEOMETER
from .split_bottom import SPEC as SPLIT_BOTTOM

SCENES = {spec.name: spec for spec in (PLANE_SHEAR, INERTIAL_SHEAR, SPLIT_BOTTOM, RHEOMETER, POLYGON_SHEAR)}
PRODUCTS = ("micromacro.pipeline.stages:figure", "micromacro.pipeline.stages:table")


def declared_stages(config):
    """Every stage the scenes declare (their own stages, figures and tables), by rule name."""
    return {stage.name: stage for spec in SCENES.values() for stage in spec.stages(config)}


def is_product(stage):
    """Whether ``stage`` is a figure or a table (rather than a stage feeding them)."""
    return stage.func in PRODUCTS


def targets(config):
    """The figures (PNG) and tables of the enabled scenes: what ``rule all`` builds."""
    return [next(iter(stage.output.values())) for spec in SCENES.values() if config[spec.name]["enabled"]
            for stage in spec.stages(config) if is_product(stage)]
