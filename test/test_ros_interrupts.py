"""The stop signal of ``run_node`` never drops a message already taken from the middleware.

No ROS processes: a HotLane over stand-in subscription handles, the real signal handler, and a
real SIGINT sent to this process from inside a callback. Before the fix, the KeyboardInterrupt
was raised in the first callback and the four messages behind it were taken and lost (the
recorder test in CI: 1999 of 2000 in the bag)."""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from typing import Any

import pytest

from airship_sim.ros import common


class _Handle:
    """The part of an rclpy subscription handle that HotLane.take uses."""

    def __init__(self, messages: list[int]) -> None:
        self._messages = list(messages)

    def take_message(self, msg_type: Any, raw: bool) -> tuple[int] | None:
        return (self._messages.pop(0),) if self._messages else None


class _Sub:
    msg_type = int


@pytest.fixture
def run_node_handler() -> Iterator[None]:
    """SIGINT handled as under run_node, restored afterwards."""
    previous = signal.signal(signal.SIGINT, common._raise_interrupt)
    common._InterruptGate.held, common._InterruptGate.pending = 0, False
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        common._InterruptGate.held, common._InterruptGate.pending = 0, False


def _lane(messages: list[int], callback: Any) -> common.HotLane:
    lane = common.HotLane.__new__(common.HotLane)
    lane._subs = [(_Sub(), _Handle(messages), False, callback, False)]
    lane._wait_set = None
    lane.taken = 0
    return lane


def test_a_sigint_during_take_is_raised_after_the_last_callback(run_node_handler: None) -> None:
    seen: list[int] = []

    def callback(msg: int) -> None:
        if msg == 0:
            os.kill(os.getpid(), signal.SIGINT)
        seen.append(msg)

    lane = _lane([0, 1, 2, 3, 4], callback)
    with pytest.raises(KeyboardInterrupt):
        lane.take()
    assert seen == [0, 1, 2, 3, 4]
    assert not common._InterruptGate.pending and common._InterruptGate.held == 0


def test_outside_a_take_the_signal_interrupts_at_once(run_node_handler: None) -> None:
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(1000):  # the handler runs between these bytecodes
            pass
        pytest.fail("no KeyboardInterrupt")  # pragma: no cover


def test_an_exception_in_a_callback_is_not_replaced_by_the_held_interrupt(
        run_node_handler: None) -> None:
    def callback(msg: int) -> None:
        os.kill(os.getpid(), signal.SIGINT)
        raise ValueError(f"bad message {msg}")

    with pytest.raises(ValueError, match="bad message 7"):
        _lane([7], callback).take()
    assert common._InterruptGate.held == 0
