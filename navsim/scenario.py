"""Loading scenarios by name or path: YAML files, ``extends``, built-in names and prefixes.

:func:`load_scenario` turns a built-in name (see ``navsim scenarios``), a path or a registered
prefix (``barn:N``) into a validated :class:`~navsim.specs.ScenarioSpec`. Random parts (the
``random`` block) stay unresolved until :func:`navsim.sampling.resolve` fixes them from a seed;
the concrete spec then has ``random=None`` and a stable :meth:`ScenarioSpec.spec_hash`.

The spec classes are :mod:`navsim.specs`; this module also re-exports
:func:`~navsim.parse.parse_scenario` and :func:`~navsim.parse.dump_scenario`, the other two
ways in and out of a scenario. Angles appear in files only as ``*_deg`` fields (or in radians under the bare name).
"""

from __future__ import annotations

import os
import stat
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from navsim import specparse
from navsim.barn.task import expand_barn, load_barn_scenario
from navsim.errors import SpecError
from navsim.paper import expand_paper
from navsim.parse import dump_scenario, parse_scenario, validate_scenario
from navsim.specs import ScenarioSpec
from navsim.specs.bounds import BOUNDS

_BASE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when present: ~10x faster
_MERGE_TAG = "tag:yaml.org,2002:merge"


class DuplicateKeyError(yaml.YAMLError):
    """A mapping in a YAML file repeats a key (YAML would silently keep the last)."""

    def __init__(self, key: Any, first: int, second: int) -> None:
        shown = repr(key) if len(repr(key)) <= 60 else repr(key)[:57] + "..."
        super().__init__(f"duplicate key {shown} at lines {first} and {second}")
        self.key, self.first, self.second = key, first, second


class StrictLoader(_BASE_LOADER):  # type: ignore[misc,valid-type]
    """The safe YAML loader (libyaml's when available) that rejects duplicate keys.

    Keys merged in with ``<<: *anchor`` may be overridden (that is what merging is for);
    a key written twice in one mapping is an error naming both lines.
    """

    def construct_mapping(self, node: yaml.Node, deep: bool = False) -> dict[Any, Any]:
        """The mapping of ``node``, after checking its own keys are distinct."""
        if isinstance(node, yaml.MappingNode):
            lines: dict[Any, int] = {}
            for key_node, _ in node.value:
                if key_node.tag == _MERGE_TAG:
                    continue
                key = self.construct_object(key_node, deep=True)
                try:
                    first = lines.get(key)
                except TypeError:  # an unhashable key: the base class reports it
                    continue
                line = key_node.start_mark.line + 1
                if first is not None:
                    raise DuplicateKeyError(key, first, line)
                lines[key] = line
        return super().construct_mapping(node, deep=deep)


def _yaml_load(text: str) -> Any:
    """One YAML document through :class:`StrictLoader`."""
    return yaml.load(text, Loader=StrictLoader)  # noqa: S506 - a safe loader


def read_yaml(path: str | Path, what: str = "scenario") -> Any:
    """Read one YAML file strictly and within bounds: the loader of every navsim input file.

    The file must be a regular file of at most ``file.bytes`` (:mod:`navsim.specs.bounds`),
    UTF-8, one YAML document without duplicate keys, at most ``file.nodes`` values with
    aliases expanded and ``file.depth`` levels deep. Scenario files, their ``extends``
    targets, suite files and their ``include`` targets are all read by this function.

    Raises:
        SpecError: one line naming the file and the problem.
    """
    p = Path(path)
    text = _read_text(p, what)
    try:
        data = _yaml_load(text)
    except DuplicateKeyError as exc:
        raise SpecError(f"{p.name}: {exc}") from None
    except yaml.YAMLError as exc:
        raise SpecError(f"{p.name}: invalid YAML{_yaml_problem(exc)}") from None
    except RecursionError:
        raise SpecError(f"{p.name}: invalid YAML: nested too deeply") from None
    except ValueError as exc:  # e.g. an integer of more than 4300 digits
        raise SpecError(f"{p.name}: invalid YAML: {str(exc).split(':')[0]}") from None
    _check_size(data, p.name)
    return data


def _read_text(p: Path, what: str) -> str:
    """The file's text: a regular file, at most ``file.bytes`` long, UTF-8."""
    limit = int(BOUNDS["file.bytes"].hi)
    try:
        st = p.stat()
        if stat.S_ISDIR(st.st_mode):
            raise SpecError(f"{p}: is a directory, not a {what} file")
        if not stat.S_ISREG(st.st_mode):
            raise SpecError(f"{p}: not a regular file (a device or a pipe?); give a {what} file")
        with open(p, "rb") as fh:
            data = fh.read(limit + 1)
    except FileNotFoundError:
        raise SpecError(f"{p}: no such {what} file") from None
    except OSError as exc:
        raise SpecError(f"{p}: cannot read: {exc.strerror or exc}") from None
    if len(data) > limit:
        raise SpecError(
            f"{p.name}: larger than {limit:,} B, the limit for a {what} file "
            f"({BOUNDS['file.bytes'].reason})"
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SpecError(
            f"{p.name}: not UTF-8 text (byte {exc.start}: 0x{data[exc.start]:02x}); "
            "is it a binary or UTF-16 file?"
        ) from None


def _yaml_problem(exc: yaml.YAMLError) -> str:
    """`` at line L, column C: problem`` of a YAML error, on one line."""
    mark = getattr(exc, "problem_mark", None)
    at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
    parts = [getattr(exc, "context", None), getattr(exc, "problem", None)]
    problem = ", ".join(str(x) for x in parts if x) or str(exc).splitlines()[0]
    return f"{at}: {' '.join(problem.split())}"


def _check_size(data: Any, name: str) -> None:
    """At most ``file.nodes`` values (aliases expanded) and ``file.depth`` levels."""
    max_nodes, max_depth = int(BOUNDS["file.nodes"].hi), int(BOUNDS["file.depth"].hi)
    count, stack = 0, [(data, 1)]
    while stack:
        obj, depth = stack.pop()
        count += 1
        if count > max_nodes:
            raise SpecError(
                f"{name}: more than {max_nodes:,} values once aliases are expanded "
                f"({BOUNDS['file.nodes'].reason})"
            )
        if depth > max_depth:
            raise SpecError(f"{name}: nested more than {max_depth} levels deep")
        if isinstance(obj, dict):
            stack += [(v, depth + 1) for kv in obj.items() for v in kv]
        elif isinstance(obj, list):
            stack += [(v, depth + 1) for v in obj]


def is_path(text: str) -> bool:
    """True when a name is a path: it contains a separator or ends in ``.yaml``/``.yml``.

    A bare name is a built-in (or prefixed) name first, even when a file or folder of that
    name exists in the working directory.

    >>> is_path("corridor"), is_path("./corridor"), is_path("mine.yaml"), is_path("barn:42")
    (False, True, True, False)
    """
    seps = {"/", os.sep} | ({os.altsep} if os.altsep else set())
    return any(sep in text for sep in seps) or text.endswith((".yaml", ".yml"))


def load_scenario_file(path: str | Path) -> ScenarioSpec:
    """Read and validate a scenario YAML file (see :func:`read_yaml`)."""
    p = Path(path)
    raw = _apply_extends(read_yaml(p), p, depth=0)
    return parse_scenario(raw, p.name)


def _deep_merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    """Mappings merge key by key (recursively); anything else in ``over`` replaces ``base``."""
    out = dict(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _deep_merge(out[k], v)
        else:
            out[k] = v
    return out


def _apply_extends(raw: Any, path: Path, depth: int) -> Any:
    """Resolve ``extends: BASE`` (a built-in name, or a path relative to this file)."""
    if not isinstance(raw, dict) or "extends" not in raw:
        return raw
    max_depth = int(BOUNDS["file.extends"].hi)
    if depth >= max_depth:
        raise SpecError(f"{path.name}: extends: more than {max_depth} levels of extends (a cycle?)")
    base_name = raw["extends"]
    if not isinstance(base_name, str) or not base_name:
        raise SpecError(
            f"{path.name}: extends: expected a scenario name or path, got {base_name!r}"[:200]
        )
    table = builtin_scenarios()
    if is_path(base_name):
        candidate = path.parent / base_name
    elif base_name in table:
        candidate = table[base_name]
    else:
        raise SpecError(
            f"{path.name}: extends: unknown scenario {base_name!r}"
            f"{specparse.suggest(base_name, list(table))} (or give a path to a .yaml file)"
        )
    base = _apply_extends(read_yaml(candidate), candidate, depth + 1)
    if not isinstance(base, dict):
        raise SpecError(f"{candidate.name}: expected a mapping at the top level")
    over = {k: v for k, v in raw.items() if k != "extends"}
    return _deep_merge(base, over)


BUILTIN_DIR = Path(__file__).parent / "scenarios"

# Prefix loaders: "barn:42" -> load_barn_scenario("42"); expanders: "barn:test" or
# "paper:static" -> the list of concrete names a suite entry stands for.
PREFIX_LOADERS: dict[str, Callable[[str], ScenarioSpec]] = {"barn": load_barn_scenario}
PREFIX_EXPANDERS: dict[str, Callable[[str], list[str]]] = {
    "barn": expand_barn,
    "paper": expand_paper,
}


def expand_scenario_names(name: str) -> list[str]:
    """The concrete scenario names a suite entry stands for (``[name]`` for plain names)."""
    prefix, sep, rest = str(name).partition(":")
    if sep and prefix in PREFIX_EXPANDERS and not is_path(str(name)):
        return list(PREFIX_EXPANDERS[prefix](rest))
    return [str(name)]


def builtin_scenarios() -> dict[str, Path]:
    """Built-in scenario names -> their YAML files."""
    return {p.stem: p for p in sorted(BUILTIN_DIR.glob("*.yaml"))}


def load_scenario(name_or_path: str | Path | ScenarioSpec) -> ScenarioSpec:
    """A built-in name (``navsim scenarios``), ``prefix:arg`` (``barn:42``) or a YAML path.

    A name with a separator or a ``.yaml`` suffix is a path; any other is a built-in or
    prefixed name first, and a file only when no such name exists (:func:`is_path`).

    Raises:
        SpecError: for unknown names (with a did-you-mean) and invalid files.
    """
    if isinstance(name_or_path, ScenarioSpec):
        return name_or_path
    text = str(name_or_path)
    if isinstance(name_or_path, Path) or is_path(text):
        return load_scenario_file(Path(text))
    prefix, sep, rest = text.partition(":")
    if sep and prefix in PREFIX_LOADERS:
        return PREFIX_LOADERS[prefix](rest)
    table = builtin_scenarios()
    if text in table:
        return load_scenario_file(table[text])
    if Path(text).is_file():
        return load_scenario_file(Path(text))
    raise SpecError(
        f"unknown scenario {text!r}{specparse.suggest(text, list(table))}"
        " (or give a path to a .yaml file)"
    )


__all__ = [
    "BUILTIN_DIR",
    "DuplicateKeyError",
    "PREFIX_EXPANDERS",
    "PREFIX_LOADERS",
    "builtin_scenarios",
    "dump_scenario",
    "expand_scenario_names",
    "is_path",
    "load_scenario",
    "load_scenario_file",
    "parse_scenario",
    "read_yaml",
    "validate_scenario",
]


# The last specs that passed the check, by value: a check costs about 1 ms for 20 obstacles
# and 20 ms for a BARN world, a lookup 0.2-0.5 ms (the harness's workers get a fresh but
# equal spec object for every episode of a scenario).
_CHECKED: OrderedDict[ScenarioSpec, None] = OrderedDict()
_CHECKED_SIZE = 64


def check_scenario(spec: ScenarioSpec) -> None:
    """Check a spec built in Python as a scenario file is checked (once per spec value).

    The rules are :func:`navsim.parse.validate_scenario`'s, a pure function of the spec, so
    an equal spec that passed recently is not checked again.

    Raises:
        SpecError: one line naming the scenario and its first problem (instead of a failure
            deep inside the world's construction, or a silently wrong episode).
    """
    try:
        if spec in _CHECKED:
            _CHECKED.move_to_end(spec)
            return
        key: ScenarioSpec | None = spec
    except (TypeError, ValueError):  # a field that cannot be hashed: check it every time
        key = None
    problem = validate_scenario(spec)
    if problem:
        raise SpecError(f"scenario {spec.name or '(unnamed)'}: {problem}")
    if key is not None:
        _CHECKED[key] = None
        if len(_CHECKED) > _CHECKED_SIZE:
            _CHECKED.popitem(last=False)
