"""Study configuration: load, fill defaults, validate against ``config/schema.yaml``.

The Snakefile calls :func:`validate` on Snakemake's ``config``; tests and the
command line call :func:`load`. A wrong key, type or range, or a NaN or infinite
number anywhere, raises :class:`ConfigError` whose message starts with the dotted
path of the key (``plane_shear.contact.kappa: 1 is less than the minimum of 10``,
``plane_shear.contact.mu: nan is not a finite number``).
"""
import copy
import math
from pathlib import Path

import jsonschema
import yaml

SCHEMA_PATH = Path(__file__).resolve().parents[2] / "config" / "schema.yaml"


class ConfigError(ValueError):
    """A configuration value that the schema rejects; the message names the key."""


def _inline_refs(node, defs):
    """Replace local ``{"$ref": "#/$defs/name"}`` nodes by (copies of) their definition."""
    if isinstance(node, dict):
        if "$ref" in node:
            return _inline_refs(copy.deepcopy(defs[node["$ref"].rsplit("/", 1)[-1]]), defs)
        return {k: _inline_refs(v, defs) for k, v in node.items() if k != "$defs"}
    if isinstance(node, list):
        return [_inline_refs(v, defs) for v in node]
    return node


def _schema():
    """The schema with its local references inlined (so defaults are reachable)."""
    with open(SCHEMA_PATH) as fh:
        schema = yaml.safe_load(fh)
    return _inline_refs(schema, schema.get("$defs", {}))


def _with_defaults(validator_class):
    """A validator that fills ``default`` values of absent properties before checking them."""
    check_properties = validator_class.VALIDATORS["properties"]

    def properties(validator, props, instance, schema):
        if isinstance(instance, dict):
            for name, sub in props.items():
                if name not in instance and "default" in sub:
                    instance[name] = copy.deepcopy(sub["default"])
        yield from check_properties(validator, props, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": properties})


def _dotted(path):
    """The dotted key path of a config value (list items by index: ``plane_shear.velocities.0``)."""
    return ".".join(str(p) for p in path) or "<top level>"


def _non_finite(node, path=()):
    """(path, value) of every NaN or infinite number in ``node``, through nested dicts and lists.

    The schema's ranges cannot refuse them: NaN fails no comparison, and +-inf passes one-sided bounds.
    """
    if isinstance(node, float) and not math.isfinite(node):
        yield path, node
    elif isinstance(node, dict):
        for key, value in node.items():
            yield from _non_finite(value, path + (key,))
    elif isinstance(node, list):
        for k, value in enumerate(node):
            yield from _non_finite(value, path + (k,))


def validate(config):
    """Fill defaults into ``config`` (in place) and validate it; returns it.

    Raises
    ------
    ConfigError
        naming the offending key's dotted path, for the first error found
        (a non-finite number before any schema error).
    """
    for path, value in _non_finite(config):
        raise ConfigError(f"{_dotted(path)}: {value} is not a finite number")
    schema = _schema()
    validator = _with_defaults(jsonschema.Draft202012Validator)(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        err = errors[0]
        key = _dotted(err.absolute_path)
        if err.validator == "additionalProperties":
            key = key if key != "<top level>" else "config"
        raise ConfigError(f"{key}: {err.message}")
    _check_continued(config)
    return config


def _check_continued(config):
    """The continued S2 runs must chain downwards from the sweep's lowest I; their κ check needs one."""
    section = config["inertial_shear"]  # always there once validated (its default is {})
    chain = [min(section["inertial_numbers"])] + list(section["continued"]["inertial_numbers"])
    if any(b >= a for a, b in zip(chain, chain[1:])):
        raise ConfigError("inertial_shear.continued.inertial_numbers: each must be below the one before it "
                          f"and the first below the sweep's lowest I = {chain[0]:g}, got {chain[1:]}")
    if section["continued"]["kappas"] and len(chain) == 1:
        raise ConfigError("inertial_shear.continued.kappas: the rigid-limit check repeats the lowest continued run; "
                          "list at least one in inertial_shear.continued.inertial_numbers")


def s2_runs(section):
    """Every S2 shear run of a validated ``inertial_shear`` section, by its nominal I as the rules name it (``:g``).

    Returns
    -------
    dict
        name -> ``{"strain": γ, "start": None}`` for the sweep (each starts from the
        packing), ``{"strain": γ_continued, "start": name}`` for a continued run
        (it starts from the last snapshot of run ``name``, the next higher I).
    """
    runs = {f"{i:g}": {"strain": section["strain"], "start": None} for i in section["inertial_numbers"]}
    above = f"{min(section['inertial_numbers']):g}"
    for i in section["continued"]["inertial_numbers"]:
        runs[f"{i:g}"] = {"strain": section["continued"]["strain"], "start": above}
        above = f"{i:g}"
    return runs


def load(path=None, overrides=None):
    """Read a YAML config (or start empty), apply ``overrides`` (nested dict), validate."""
    config = {}
    if path is not None:
        with open(path) as fh:
            config = yaml.safe_load(fh) or {}
    for key, value in (overrides or {}).items():
        config[key] = value
    return validate(config)


# Which keys of a scene's section each stage reads: a rule's params hold only
# these, so Snakemake reruns a stage only when something it uses changed.
_COMMON = ("grains", "contact", "integration", "width", "height", "solid_fraction", "pressure")
_S2 = ("grains", "contact", "integration", "pressure")
_S2_CELL = ("width", "height", "wall_thickness")
_S2_RUN = ("min_time", "samples", "snapshots")  # the strain is per run (s2_runs)
STAGE_KEYS = {
    "plane_shear": {
        "packing": _COMMON + ("packing_time",),
        "run": _COMMON + ("servo_damping_ratio", "duration", "min_strain", "series_every", "snapshot_every"),
        "fields": ("grains", "coarse_grain"),
        "rheology": ("grains", "pressure", "height", "coarse_grain"),
        "transient": ("coarse_grain",),
        "compare": ("height", "coarse_grain"),
        "cost": _COMMON + ("servo_damping_ratio", "packing_time", "duration", "min_strain", "series_every",
                           "snapshot_every",
                           "coarse_grain", "cost"),
    },
    "inertial_shear": {
        "rcp": _S2 + ("compression", "rcp"),
        "packing": _S2 + _S2_CELL + ("compression",),
        "run": _S2 + _S2_CELL + _S2_RUN,
        "probe": _S2 + _S2_CELL + _S2_RUN + ("probe", "coarse_grain"),
        "rigid": _S2 + _S2_CELL + _S2_RUN + ("coarse_grain",),
        "fields": ("grains", "coarse_grain"),
        "steady": ("grains", "pressure", "coarse_grain"),
        "compare": ("contact", "integration"),
    },
}


def stage_params(config, scene, stage):
    """The part of ``config[scene]`` that ``stage`` depends on (a new dict)."""
    section = config[scene]
    return {key: copy.deepcopy(section[key]) for key in STAGE_KEYS[scene][stage]}
