"""Message definitions (ros2msg schema text) and RIHS01 type hashes from installed share/ files.

The ROS 2 wheels install, for each interface package, ``<prefix>/share/<pkg>/msg/<T>.msg`` (the
definition) and ``<T>.json`` (the type description with its RIHS01 hashes). The prefixes are
taken from AMENT_PREFIX_PATH, then the running interpreter's prefix (the venv). No rclpy.

The schema text is the one rosbag2 (Jazzy) writes into MCAP with encoding ``ros2msg``: the root
type's .msg text, then for each dependency, depth first and each type once, a line of 80 ``=``,
a line ``MSG: pkg/Type`` and that type's .msg text.
"""

from __future__ import annotations

import json
import os
import re
import sys
from functools import lru_cache
from pathlib import Path

from .errors import MessageDefinitionError

__all__ = [
    "PRIMITIVE_TYPES",
    "find_share_dirs",
    "message_definition",
    "normalize_type",
    "schema_text",
    "type_hash",
]

SEPARATOR = "=" * 80

PRIMITIVE_TYPES = frozenset(
    {
        "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
        "int32", "uint32", "int64", "uint64", "string", "wstring",
    }
)

_TYPE_RE = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)/(?:msg/)?([A-Za-z_][A-Za-z0-9_]*)$")


def normalize_type(msgtype: str) -> str:
    """Return ``pkg/msg/Type`` for ``pkg/Type`` or ``pkg/msg/Type``; raise on anything else."""
    match = _TYPE_RE.match(msgtype.strip())
    if match is None:
        msg = f"not a message type name: {msgtype!r} (expected 'pkg/msg/Type')"
        raise MessageDefinitionError(msg)
    return f"{match.group(1)}/msg/{match.group(2)}"


def _short(msgtype: str) -> str:
    pkg, _, name = normalize_type(msgtype).split("/")
    return f"{pkg}/{name}"


def find_share_dirs() -> list[Path]:
    """Share directories searched for interfaces: AMENT_PREFIX_PATH entries, then sys.prefix."""
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    prefixes.append(sys.prefix)
    out: list[Path] = []
    for prefix in prefixes:
        share = Path(prefix) / "share"
        if share.is_dir() and share not in out:
            out.append(share)
    return out


def _find_file(msgtype: str, suffix: str) -> Path:
    pkg, _, name = normalize_type(msgtype).split("/")
    dirs = find_share_dirs()
    for share in dirs:
        candidate = share / pkg / "msg" / f"{name}{suffix}"
        if candidate.is_file():
            return candidate
    searched = ", ".join(str(d) for d in dirs) or "(none)"
    msg = (
        f"no {name}{suffix} for message type {msgtype!r} under share/{pkg}/msg in: {searched}"
        " (set AMENT_PREFIX_PATH to the install prefix of that package)"
    )
    raise MessageDefinitionError(msg)


@lru_cache(maxsize=256)
def message_definition(msgtype: str) -> str:
    """The .msg text of ``msgtype`` (``pkg/msg/Type``), as installed."""
    return _find_file(msgtype, ".msg").read_text(encoding="utf-8")


def _field_types(pkg: str, text: str) -> list[str]:
    """Non-primitive field types (``pkg/msg/Type``) of a .msg text, in order of appearance."""
    deps: list[str] = []
    for raw_line in text.splitlines():
        line = raw_line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) < 2:
            continue
        ftype = parts[0]
        if "=" in parts[1] or (len(parts) > 2 and parts[2].startswith("=")):
            continue  # a constant: always primitive
        ftype = re.sub(r"\[.*\]$", "", ftype)  # arrays: T[], T[N], T[<=N]
        ftype = re.sub(r"<=\d+$", "", ftype)  # bounded strings
        if ftype in PRIMITIVE_TYPES:
            continue
        if ftype == "Header":
            ftype = "std_msgs/Header"
        full = normalize_type(ftype if "/" in ftype else f"{pkg}/{ftype}")
        deps.append(full)
    return deps


@lru_cache(maxsize=256)
def schema_text(msgtype: str) -> str:
    """The ros2msg schema of ``msgtype``: root text plus every dependency, depth first, once."""
    root = normalize_type(msgtype)
    parts = [message_definition(root).rstrip("\n")]
    seen = {root}

    def visit(t: str) -> None:
        for dep in _field_types(t.split("/")[0], message_definition(t)):
            if dep in seen:
                continue
            seen.add(dep)
            parts.append(f"{SEPARATOR}\nMSG: {_short(dep)}\n{message_definition(dep).rstrip()}")
            visit(dep)

    visit(root)
    return "\n".join(parts) + "\n"


@lru_cache(maxsize=256)
def type_hash(msgtype: str) -> str:
    """The RIHS01 type hash (``RIHS01_<64 hex>``) of ``msgtype`` from its installed .json."""
    full = normalize_type(msgtype)
    path = _find_file(full, ".json")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        for entry in data["type_hashes"]:
            if entry["type_name"] == full:
                return str(entry["hash_string"])
    except (ValueError, KeyError, TypeError) as exc:
        msg = f"cannot read the type hash of {full!r} from {path}: {exc}"
        raise MessageDefinitionError(msg) from None
    msg = f"{path} holds no type hash for {full!r}"
    raise MessageDefinitionError(msg)
