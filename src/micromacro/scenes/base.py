"""The scene declaration: what the generic rules and stage functions need to know of a scene.

A scene is declared once (:class:`Scene`, one ``SPEC`` per scene package, registered in
:data:`micromacro.scenes.SCENES`): its config section and the keys each stage reads, its runs,
its hooks for the generic stages, and its own stages, figures and tables. Hooks and stage
functions are named ``"module:function"`` and imported only when a job runs, so that reading
the declarations (the Snakefile does, at every start) imports no physics.
"""
import importlib
from dataclasses import dataclass, field
from typing import Callable


def resolve(ref):
    """The object named by ``"package.module:attribute"``."""
    module, _, name = ref.partition(":")
    return getattr(importlib.import_module(module), name)


@dataclass(frozen=True)
class Run:
    """One shear run: its name (the ``{run}`` wildcard), the run it continues (None: from a packing), its own
    parameters (``params['run']`` of its rule) and, for a scene with several packings, the name of the one it
    starts from (``results/packings/<scene>/<packing>.h5``; None: the scene's ``results/packings/<scene>.h5``)."""

    name: str
    start: str | None = None
    params: dict = field(default_factory=dict)
    packing: str | None = None

    def start_path(self, scene):
        """The artifact this run starts from: the run it continues, or its packing."""
        if self.start is not None:
            return f"results/runs/{scene}/{self.start}.h5"
        return f"results/packings/{scene}/{self.packing}.h5" if self.packing else f"results/packings/{scene}.h5"


@dataclass(frozen=True)
class Stage:
    """A rule declared by a scene beyond the generic ones (``rules/scenes.smk``): its name, the rule
    function serving it (``module:function``), its outputs (name -> path, wildcards allowed), inputs
    (name -> path or list, or a function of the wildcards), params, and the keyword ``options`` its
    function gets. Log and benchmark paths mirror the first output under ``results/logs`` and
    ``results/benchmarks`` (figures and tables have no benchmark); ``report`` (caption path, category)
    puts the first output in the report."""

    name: str
    func: str
    output: dict
    input: dict | Callable = field(default_factory=dict)
    params: dict = field(default_factory=dict)
    options: dict = field(default_factory=dict)
    threads: int = 1
    mem_mb: int = 2000
    runtime: int = 5
    report: tuple | None = None

    def mirror(self, folder, suffix):
        """The first output's path moved under ``results/<folder>`` with ``suffix`` for its extension."""
        path = next(iter(self.output.values()))
        stem = path.removeprefix("results/").rsplit(".", 1)[0]
        return f"results/{folder}/{stem}{suffix}"


def figure(name, draw, inputs, category, params=None):
    """The stage of figure ``name``: ``draw`` (``module:function``) of ``inputs`` into
    ``results/figures/<name>.png`` and ``.pdf``, in the report with ``rules/captions/<name>.rst``."""
    return Stage(name, "micromacro.pipeline.stages:figure", {"figure": f"results/figures/{name}.png",
                                                              "pdf": f"results/figures/{name}.pdf"},
                 inputs, params or {}, {"draw": draw}, report=(f"captions/{name}.rst", category))


def table(name, build, inputs, category, params=None):
    """The stage of table ``name``: ``build`` (``module:function``, a DataFrame) of ``inputs`` into
    ``results/tables/<name>.csv``, in the report with ``rules/captions/<name>.rst``."""
    return Stage(name, "micromacro.pipeline.stages:table", {"table": f"results/tables/{name}.csv"}, inputs,
                 params or {}, {"build": build}, report=(f"captions/{name}.rst", category))


@dataclass(frozen=True)
class Scene:
    """A scene as the pipeline sees it.

    Attributes
    ----------
    name : str
        Its config section, its ``{scene}`` wildcard and its folder under ``results/<stage>/``.
    category : str
        Its heading in the report.
    scene : str
        ``module:Class`` of its resolved parameters (``from_config`` of its config section):
        what :func:`micromacro.pipeline.common.read_scene` rebuilds from an artifact.
    keys : dict
        Stage -> the keys of its config section the stage reads (a rule's ``params['scene']``:
        :func:`micromacro.config.stage_params`), so a stage reruns only when one of them changes.
    runs : callable
        Its config section -> list of :class:`Run`.
    hooks : dict
        ``module:function`` of the generic stages' scene-specific parts:
        ``packing(cfg, rng, logger[, name]) -> (snapshot, stats)`` (``name``: a named packing,
        :attr:`Run.packing`), ``shear(cfg, run, start, logger, checkpoint) -> (sim, series, snapshots,
        wall s, CPU s, stats)``, ``fields(snapshots, cfg, logger, meta) -> Fields`` (``meta``: the run's
        provenance), ``steady_row(scene, provenance, fields, snapshots, series, t_from, cfg) -> dict``;
        where another scene shears its grains (the rheometer), ``material(section) -> (dimension, size law,
        k_n)`` of its grains, contact, integration and pressure keys.
    fits : tuple of micromacro.analysis.fitting.Fit
        The laws fitted to its steady table.
    steady_order : str or None
        Column the steady table is sorted by (None: the order of the runs).
    stages : callable
        The config -> list of :class:`Stage`: its own stages, figures and tables.
    check : callable or None
        Its validated config section -> None, raising ``ConfigError`` where keys disagree.
    derive : callable or None
        The whole validated config -> None, filling keys of its section that come from other sections
        (the rheometer copies the materials it shears), before ``check``.
    """

    name: str
    category: str
    scene: str
    keys: dict
    runs: Callable
    hooks: dict
    fits: tuple
    stages: Callable
    steady_order: str | None = None
    check: Callable | None = None
    derive: Callable | None = None

    def hook(self, name):
        """The hook function ``name`` (imported now)."""
        return resolve(self.hooks[name])

    def run_table(self, config):
        """Its runs by name."""
        return {run.name: run for run in self.runs(config[self.name])}
