"""Validated, frozen parameter sets: one dataclass per component, loaded from TOML tables.

Each field is declared once with :func:`param`, carrying its default, unit, description and
bounds. Construction validates every field; :meth:`Parameters.from_dict` additionally rejects
unknown keys and names the source file and dotted key in every error.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Mapping, Sequence
from typing import Any, ClassVar, Self

from cocarry.errors import InvalidParameter


def _field_default(field: dataclasses.Field[Any]) -> Any:
    """A dataclass field's declared default (None when it has none)."""
    if field.default_factory is not dataclasses.MISSING:
        return field.default_factory()
    return None if field.default is dataclasses.MISSING else field.default


def param(
    default: Any,
    unit: str,
    doc: str,
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    choices: Sequence[str] | None = None,
    length: int | None = None,
) -> Any:
    """Declare a parameter field.

    Args:
        default: Default value (tuples for vectors; never a mutable list).
        unit: SI unit, e.g. ``"N/m"``; ``"-"`` for dimensionless.
        doc: One-line description.
        gt: Exclusive lower bound (numbers and every element of vectors).
        ge: Inclusive lower bound.
        lt: Exclusive upper bound.
        le: Inclusive upper bound.
        choices: Allowed values of a string field.
        length: Required length of a vector field.
    """
    if isinstance(default, list | dict | set):
        raise TypeError("param defaults must be immutable; use a tuple")
    meta = {
        "unit": unit,
        "doc": doc,
        "gt": gt,
        "ge": ge,
        "lt": lt,
        "le": le,
        "choices": tuple(choices) if choices is not None else None,
        "length": length,
    }
    if dataclasses.is_dataclass(default):
        return dataclasses.field(default_factory=lambda: default, metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


def _describe(meta: Mapping[str, Any], kind: str) -> str:
    parts = [kind]
    if meta.get("length") is not None:
        parts.append(f"of length {meta['length']}")
    bounds = []
    for key, sym in (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<=")):
        if meta.get(key) is not None:
            bounds.append(f"{sym} {meta[key]}")
    if bounds:
        parts.append(" and ".join(bounds))
    if meta.get("choices"):
        parts.append("one of " + ", ".join(repr(c) for c in meta["choices"]))
    if meta.get("unit") and meta["unit"] != "-":
        parts.append(f"in [{meta['unit']}]")
    return " ".join(parts)


def _check_number(key: str, value: Any, meta: Mapping[str, Any], kind: str, source: str | None):
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InvalidParameter(key, value, _describe(meta, kind), source)
    if not math.isfinite(value):
        noun = kind.removeprefix("an ").removeprefix("a ")
        raise InvalidParameter(key, value, _describe(meta, "a finite " + noun), source)
    checks = (
        ("gt", lambda v, b: v > b),
        ("ge", lambda v, b: v >= b),
        ("lt", lambda v, b: v < b),
        ("le", lambda v, b: v <= b),
    )
    for name, ok in checks:
        bound = meta.get(name)
        if bound is not None and not ok(value, bound):
            raise InvalidParameter(key, value, _describe(meta, kind), source)


_TYPE_HINTS: dict[type, dict[str, Any]] = {}


def _type_hints(cls: type) -> dict[str, Any]:
    """The resolved annotations of a parameter class (resolved once: a live Reset builds
    dozens of parameter sets while the 200 Hz loop runs)."""
    hints = _TYPE_HINTS.get(cls)
    if hints is None:
        hints = _TYPE_HINTS[cls] = typing.get_type_hints(cls)
    return hints


def _resolve_type(tp: Any) -> tuple[Any, bool]:
    """Return (inner type, optional) of a possibly ``X | None`` annotation."""
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(args) == 1:
            return args[0], True
    return tp, False


class Parameters:
    """Mixin for frozen parameter dataclasses: validation on construction, loading from dicts."""

    _source: ClassVar[str | None] = None

    def __post_init__(self) -> None:
        hints = _type_hints(type(self))
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            value = getattr(self, f.name)
            converted = _validate(f.name, value, hints[f.name], f.metadata, None)
            if converted is not value:
                object.__setattr__(self, f.name, converted)
        self.validate()

    def validate(self) -> None:
        """Cross-field checks; override and raise InvalidParameter."""

    @classmethod
    def from_dict(
        cls,
        data: Mapping[str, Any],
        *,
        source: str | None = None,
        prefix: str = "",
        base: Self | None = None,
    ) -> Self:
        """Build from a (TOML) mapping, rejecting unknown keys.

        A key the mapping leaves out keeps its value in ``base`` (the class's defaults when
        None). A nested table starts from its field's declared default, not from its class's:
        ``[regulator] gain_x = 2.5`` on the humanoid keeps the humanoid's other regulator
        values.

        Args:
            data: Mapping of field names to values; nested tables for nested parameter sets.
            source: Name of the file the mapping was read from, for error messages.
            prefix: Dotted path of this table inside the file, for error messages.
            base: The parameters the mapping's keys replace.
        """
        if not isinstance(data, Mapping):
            raise InvalidParameter(prefix or cls.__name__, data, "a table", source)
        hints = typing.get_type_hints(cls)
        fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
        kwargs: dict[str, Any] = {}
        for key, value in data.items():
            dotted = f"{prefix}.{key}" if prefix else key
            if key not in fields:
                raise InvalidParameter(dotted, value, "keys: " + ", ".join(sorted(fields)), source)
            tp, _ = _resolve_type(hints[key])
            if isinstance(tp, type) and issubclass(tp, Parameters):
                nested = getattr(base, key) if base is not None else _field_default(fields[key])
                kwargs[key] = tp.from_dict(
                    value,
                    source=source,
                    prefix=dotted,
                    base=nested if isinstance(nested, tp) else None,
                )
            else:
                kwargs[key] = _validate(dotted, value, hints[key], fields[key].metadata, source)
        try:
            return cls(**kwargs) if base is None else dataclasses.replace(base, **kwargs)  # type: ignore[type-var]
        except InvalidParameter as exc:
            if exc.source is None and source is not None:
                dotted = f"{prefix}.{exc.key}" if prefix and "." not in exc.key else exc.key
                raise InvalidParameter(dotted, exc.value, exc.allowed, source) from None
            raise

    def to_dict(self) -> dict[str, Any]:
        """Plain (TOML/JSON-serialisable) mapping of the parameters."""
        out: dict[str, Any] = {}
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            value = getattr(self, f.name)
            if isinstance(value, Parameters):
                out[f.name] = value.to_dict()
            elif isinstance(value, tuple):
                out[f.name] = [v.to_dict() if isinstance(v, Parameters) else v for v in value]
            else:
                out[f.name] = value
        return out

    @classmethod
    def describe(cls) -> list[tuple[str, str, str, str]]:
        """(name, default, unit, doc) for every field, for docs and ``--help``."""
        rows = []
        for f in dataclasses.fields(cls):  # type: ignore[arg-type]
            default = f.default if f.default is not dataclasses.MISSING else "(table)"
            rows.append(
                (f.name, repr(default), f.metadata.get("unit", ""), f.metadata.get("doc", ""))
            )
        return rows


def _validate(
    key: str, value: Any, annotation: Any, meta: Mapping[str, Any], source: str | None
) -> Any:
    tp, optional = _resolve_type(annotation)
    if value is None:
        if optional:
            return None
        raise InvalidParameter(key, value, _describe(meta, "a value"), source)
    if isinstance(tp, type) and issubclass(tp, Parameters):
        if not isinstance(value, tp):
            raise InvalidParameter(key, value, f"a {tp.__name__} table", source)
        return value
    if tp is float:
        _check_number(key, value, meta, "a number", source)
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise InvalidParameter(key, value, _describe(meta, "an integer"), source)
        _check_number(key, value, meta, "an integer", source)
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise InvalidParameter(key, value, "true or false", source)
        return value
    if tp is str:
        if not isinstance(value, str):
            raise InvalidParameter(key, value, _describe(meta, "a string"), source)
        choices = meta.get("choices")
        if choices and value not in choices:
            raise InvalidParameter(key, value, _describe(meta, "a string"), source)
        return value
    origin = typing.get_origin(tp)
    if origin is tuple:
        args = typing.get_args(tp)
        if not isinstance(value, list | tuple):
            raise InvalidParameter(key, value, _describe(meta, "an array"), source)
        length = meta.get("length")
        if length is not None and len(value) != length:
            raise InvalidParameter(key, value, _describe(meta, "an array"), source)
        elem = args[0] if args else float
        if (len(args) == 2 and args[1] is Ellipsis) or len(args) == 1:
            elem = args[0]
        elif args and all(a is args[0] for a in args):
            elem = args[0]
            if length is None and len(value) != len(args):
                raise InvalidParameter(
                    key, value, _describe({**meta, "length": len(args)}, "an array"), source
                )
        out = []
        for i, item in enumerate(value):
            if isinstance(elem, type) and issubclass(elem, Parameters):
                if isinstance(item, elem):
                    out.append(item)
                else:
                    out.append(elem.from_dict(item, source=source, prefix=f"{key}[{i}]"))
            else:
                out.append(_validate(f"{key}[{i}]", item, elem, {**meta, "length": None}, source))
        return tuple(out)
    return value
