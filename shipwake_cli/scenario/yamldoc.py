"""Read a YAML file safely into plain Python data, remembering where each value was.

ruamel.yaml's round-trip loader keeps line and column on mappings and
sequences, builds no Python objects from tags, and refuses duplicate keys. We
turn its result into plain dicts, lists, str, int, float, bool and None, and
record the 1-based position of every key and value by its path, so any later
check can point at ``FILE:LINE:COL``.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.comments import CommentedMap, CommentedSeq, TaggedScalar
from ruamel.yaml.constructor import DuplicateKeyError
from ruamel.yaml.error import MarkedYAMLError, YAMLError

from shipwake_cli.errors import Location, ScenarioError

Path_ = tuple[str | int, ...]

_STANDARD_TAG_PREFIX = "tag:yaml.org,2002:"
_PLAIN_TAGS = {"map", "seq", "str", "int", "float", "bool", "null"}


@dataclass
class YamlDocument:
    """Plain data from a YAML file and the positions of its parts.

    values : path -> (line, column) of the value, 1-based
    keys : path -> (line, column) of the mapping key that holds the value
    """

    file: Path
    data: Any
    values: dict[Path_, tuple[int, int]] = field(default_factory=dict)
    keys: dict[Path_, tuple[int, int]] = field(default_factory=dict)

    def location(self, path: Path_, *, key: bool = False) -> Location:
        """Where ``path`` is (its key if ``key``), or its nearest ancestor that has a place."""
        table = self.keys if key else self.values
        probe = tuple(path)
        while probe:
            if probe in table:
                return Location(self.file, *table[probe])
            if probe in self.values:
                return Location(self.file, *self.values[probe])
            probe = probe[:-1]
        return Location(self.file, *self.values.get((), (1, 1)))


def _mark_location(file: Path, mark: Any) -> Location:
    if mark is None:
        return Location(file)
    return Location(file, mark.line + 1, mark.column + 1)


def _tag_of(node: Any) -> str | None:
    tag = getattr(node, "tag", None)
    value = getattr(tag, "value", None) if tag is not None else None
    if not value:
        return None
    if value.startswith(_STANDARD_TAG_PREFIX):
        short = value[len(_STANDARD_TAG_PREFIX) :]
        return None if short in _PLAIN_TAGS else "!!" + short
    return value


class _Converter:
    def __init__(self, doc: YamlDocument) -> None:
        self.doc = doc

    def refuse_tag(self, node: Any, path: Path_) -> None:
        tag = _tag_of(node)
        if tag is not None:
            raise ScenarioError(
                self.doc.location(path),
                ".".join(map(str, path)),
                f"YAML tag {tag} is not allowed",
                "plain YAML only: mappings, lists, numbers, strings, true/false, null",
            )

    def convert(self, node: Any, path: Path_) -> Any:
        self.refuse_tag(node, path)
        if isinstance(node, CommentedMap):
            return self.mapping(node, path)
        if isinstance(node, CommentedSeq):
            return self.sequence(node, path)
        if isinstance(node, TaggedScalar):
            return str(node.value)
        return self.scalar(node)

    def mapping(self, node: CommentedMap, path: Path_) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key, value in node.items():
            name = str(key)
            child = (*path, name)
            kline, kcol = node.lc.key(key)
            vline, vcol = node.lc.value(key)
            self.doc.keys[child] = (kline + 1, kcol + 1)
            self.doc.values[child] = (vline + 1, vcol + 1)
            out[name] = self.convert(value, child)
        return out

    def sequence(self, node: CommentedSeq, path: Path_) -> list[Any]:
        out = []
        for index, value in enumerate(node):
            child = (*path, index)
            line, col = node.lc.item(index)
            self.doc.values[child] = (line + 1, col + 1)
            out.append(self.convert(value, child))
        return out

    @staticmethod
    def scalar(node: Any) -> Any:
        if node is None or isinstance(node, bool):
            return node
        if isinstance(node, int):
            return int(node)
        if isinstance(node, float):
            return float(node)
        if isinstance(node, str):
            return str(node)
        if isinstance(node, _dt.date | _dt.datetime):
            return node.isoformat()
        return str(node)


def _read_text(path: Path) -> str:
    where = Location(path)
    if path.is_dir():
        raise ScenarioError(where, "scenario", "is a directory", "give a YAML scenario file")
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise ScenarioError(
            where, "scenario", "no such file", "give a YAML scenario file"
        ) from None
    except OSError as exc:
        raise ScenarioError(where, "scenario", f"cannot be read: {exc.strerror}") from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError(
            where, "scenario", f"is not UTF-8 text (byte {exc.start})", "a YAML text file"
        ) from None


def load_yaml(path: Path) -> YamlDocument:
    """Load ``path`` as plain data with positions; raise :class:`ScenarioError` on any problem."""
    text = _read_text(path)
    yaml = YAML(typ="rt")
    yaml.allow_duplicate_keys = False
    try:
        node = yaml.load(text)
    except DuplicateKeyError as exc:
        key = getattr(exc, "problem", "") or "duplicate key"
        raise ScenarioError(
            _mark_location(path, exc.problem_mark), "scenario", key.strip(), "each key once"
        ) from None
    except MarkedYAMLError as exc:
        problem = (exc.problem or exc.context or "invalid YAML").strip()
        raise ScenarioError(
            _mark_location(path, exc.problem_mark), "scenario", f"YAML syntax error: {problem}"
        ) from None
    except YAMLError as exc:
        raise ScenarioError(Location(path), "scenario", f"YAML error: {exc}") from None
    doc = YamlDocument(path, None)
    if node is None:
        raise ScenarioError(
            Location(path), "scenario", "the file is empty", "a mapping starting with version: 1"
        )
    if isinstance(node, CommentedMap | CommentedSeq):
        doc.values[()] = (node.lc.line + 1, node.lc.col + 1)
    doc.data = _Converter(doc).convert(node, ())
    return doc


def locate(path: Path, keys: Path_) -> Location:
    """Where the value at ``keys`` is in the scenario file ``path`` (read again).

    For errors raised after loading, by checks that work on the built scenario
    (:mod:`shipwake_cli.pipeline.limits`): the file is read once more only then.
    """
    try:
        return load_yaml(path).location(tuple(keys))
    except ScenarioError:
        return Location(path)
