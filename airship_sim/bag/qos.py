"""QoS profiles as plain data, serialised the way rosbag2 (Jazzy, metadata version 9) does.

A :class:`QosProfile` mirrors rmw_qos_profile_t without rclpy. ``to_v9_dict`` gives the mapping
that rosbag2 writes into metadata.yaml (``offered_qos_profiles``, a list) and, as a YAML string,
into the MCAP channel metadata. Durations are (sec, nsec); rosbag2 writes "infinite" as
sec 9223372036, nsec 854775807 (RMW_DURATION_INFINITE).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import yaml

__all__ = ["DURATION_INFINITE_NS", "QosProfile", "dump_qos_yaml", "parse_qos_list"]

DURATION_INFINITE_NS = 9223372036854775807

HISTORIES = ("system_default", "keep_last", "keep_all", "unknown")
RELIABILITIES = ("system_default", "reliable", "best_effort", "unknown", "best_available")
DURABILITIES = ("system_default", "transient_local", "volatile", "unknown", "best_available")
LIVELINESSES = ("system_default", "automatic", "", "manual_by_topic", "unknown", "best_available")


def _duration(ns: int) -> dict[str, int]:
    ns = min(max(int(ns), 0), DURATION_INFINITE_NS)
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


@dataclass(frozen=True)
class QosProfile:
    """One offered QoS profile (names as in rmw: 'reliable', 'transient_local', ...).

    Durations in nanoseconds; 0 means "default" (unspecified) as in rmw.
    """

    history: str = "keep_last"
    depth: int = 10
    reliability: str = "reliable"
    durability: str = "volatile"
    deadline_ns: int = 0
    lifespan_ns: int = 0
    liveliness: str = "automatic"
    liveliness_lease_duration_ns: int = 0
    avoid_ros_namespace_conventions: bool = False

    def __post_init__(self) -> None:
        for field, value, allowed in (
            ("history", self.history, HISTORIES),
            ("reliability", self.reliability, RELIABILITIES),
            ("durability", self.durability, DURABILITIES),
            ("liveliness", self.liveliness, LIVELINESSES),
        ):
            if value not in allowed or not value:
                msg = f"QoS {field} {value!r} is not one of {[a for a in allowed if a]}"
                raise ValueError(msg)
        if self.depth < 0:
            msg = f"QoS depth {self.depth} must be >= 0"
            raise ValueError(msg)

    def to_v9_dict(self) -> dict[str, Any]:
        """The mapping rosbag2 metadata version 9 stores for this profile."""
        return {
            "history": self.history,
            "depth": int(self.depth),
            "reliability": self.reliability,
            "durability": self.durability,
            "deadline": _duration(self.deadline_ns),
            "lifespan": _duration(self.lifespan_ns),
            "liveliness": self.liveliness,
            "liveliness_lease_duration": _duration(self.liveliness_lease_duration_ns),
            "avoid_ros_namespace_conventions": bool(self.avoid_ros_namespace_conventions),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> QosProfile:
        """Inverse of :meth:`to_v9_dict`; integer enum values (version 8) are accepted too."""

        def enum(key: str, names: Sequence[str], default: str) -> str:
            value = data.get(key, default)
            if isinstance(value, int):
                return names[value] if 0 <= value < len(names) and names[value] else "unknown"
            return str(value).lower()

        def dur(key: str) -> int:
            value = data.get(key) or {}
            return int(value.get("sec", 0)) * 1_000_000_000 + int(value.get("nsec", 0))

        return cls(
            history=enum("history", HISTORIES, "keep_last"),
            depth=int(data.get("depth", 0)),
            reliability=enum("reliability", RELIABILITIES, "reliable"),
            durability=enum("durability", DURABILITIES, "volatile"),
            deadline_ns=dur("deadline"),
            lifespan_ns=dur("lifespan"),
            liveliness=enum("liveliness", LIVELINESSES, "automatic"),
            liveliness_lease_duration_ns=dur("liveliness_lease_duration"),
            avoid_ros_namespace_conventions=bool(data.get("avoid_ros_namespace_conventions")),
        )


def dump_qos_yaml(profiles: Sequence[QosProfile]) -> str:
    """The YAML text of a profile list (the MCAP channel metadata value); '' for none."""
    if not profiles:
        return ""
    return yaml.safe_dump([p.to_v9_dict() for p in profiles], sort_keys=False).strip()


def parse_qos_list(value: object) -> list[QosProfile]:
    """Profiles from a metadata.yaml value: a list (version 9) or a YAML string (version 8)."""
    if not value:
        return []
    items = yaml.safe_load(value) if isinstance(value, str) else value
    if not isinstance(items, list):
        msg = f"offered_qos_profiles is not a list: {value!r}"
        raise ValueError(msg)
    return [QosProfile.from_dict(x) for x in items if isinstance(x, Mapping)]
