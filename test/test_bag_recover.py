"""Recovery of interrupted recordings (airship_sim.bag.recover; pure, no ROS running).

The reference is the list of messages the test itself handed to the writer: a recovered
bag must hold exactly a prefix of it, in order, byte for byte.
"""

from __future__ import annotations

import struct
from pathlib import Path

import pytest
import yaml

from airship_sim.bag import BagReader
from airship_sim.bag.errors import BagExistsError, BagFormatError, BagNotFoundError
from airship_sim.bag.qos import QosProfile
from airship_sim.bag.reader import resolve_bag_path
from airship_sim.bag.recover import main, recover_bag
from airship_sim.bag.writer import BagWriter

N_MESSAGES = 600


def _cdr_string(text: str) -> bytes:
    """A std_msgs/msg/String in CDR (little endian): header, length, bytes, NUL."""
    raw = text.encode() + b"\0"
    return b"\0\1\0\0" + struct.pack("<I", len(raw)) + raw


def interrupted_bag(folder: Path, compression: str = "zstd") -> list[tuple[str, int, bytes]]:
    """A recording killed before close(): the writer stops without finishing, so the
    folder holds only ``<run>_0.mcap.partial``. Returns what was handed to the writer."""
    w = BagWriter(folder, chunk_size=2048, compression=compression)  # type: ignore[arg-type]
    w.open()
    w.add_topic("/airship/events", "std_msgs/msg/String", qos=[QosProfile(depth=7)])
    w.add_topic("/airship/notes", "std_msgs/msg/String")
    sent = []
    for i in range(N_MESSAGES):
        topic = "/airship/notes" if i % 3 == 0 else "/airship/events"
        data = _cdr_string(f"message {i} " + "x" * (i % 23))
        w.write(topic, data, 1_000_000 + 1000 * i)
        sent.append((topic, 1_000_000 + 1000 * i, data))
    w.abort()
    return sent


def _read(folder: Path) -> list[tuple[str, int, bytes]]:
    with BagReader(folder) as r:
        return [(m.topic, m.log_time_ns, m.data) for m in r.messages()]


@pytest.mark.parametrize("compression", ["zstd", "none"])
def test_a_cut_off_recording_is_finished_with_the_messages_before_the_cut(
        tmp_path: Path, compression: str) -> None:
    folder = tmp_path / "run1"
    sent = interrupted_bag(folder, compression)
    partial = folder / "run1_0.mcap.partial"
    size = partial.stat().st_size
    with open(partial, "r+b") as f:  # the crash also cut the file in its last chunk
        f.truncate(size * 3 // 4)
    with pytest.raises(BagNotFoundError, match="bag_recover"):
        resolve_bag_path(folder)
    rep = recover_bag(folder)
    got = _read(folder)
    assert rep.message_count == len(got)
    assert 0 < len(got) < N_MESSAGES
    # roughly three quarters of the file's messages survive; none is altered
    assert len(got) > N_MESSAGES // 2
    assert got == sent[:len(got)]
    assert rep.topic_count == 2
    assert rep.unreadable_bytes > 0
    assert sorted(p.name for p in folder.iterdir()) == ["metadata.yaml", "run1_0.mcap"]
    assert not any(p.name.startswith(".") for p in tmp_path.iterdir())  # no work folder
    meta = yaml.safe_load((folder / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["message_count"] == len(got)
    assert meta["custom_data"]["recovered_from"] == "run1_0.mcap.partial"
    assert meta["custom_data"]["recovered_messages"] == str(len(got))
    with BagReader(folder) as r:
        qos = {t.name: t.qos for t in r.topics.values()}
    assert [p.depth for p in qos["/airship/events"]] == [7]
    assert qos["/airship/notes"] == []


def test_a_corrupt_chunk_ends_the_recovery_there(tmp_path: Path) -> None:
    folder = tmp_path / "run2"
    sent = interrupted_bag(folder, "none")
    partial = folder / "run2_0.mcap.partial"
    blob = bytearray(partial.read_bytes())
    at = blob.find(b"message 300 ")
    assert at > 0
    blob[at + 8] ^= 0xFF  # one flipped byte inside a chunk: its CRC no longer matches
    partial.write_bytes(bytes(blob))
    recover_bag(folder)
    got = _read(folder)
    assert got == sent[:len(got)]
    assert 0 < len(got) <= 300


def test_an_interrupted_recording_without_loss(tmp_path: Path) -> None:
    """Nothing cut: every message that reached the file comes back."""
    folder = tmp_path / "run3"
    sent = interrupted_bag(folder)
    recover_bag(folder)
    got = _read(folder)
    assert got == sent[:len(got)]
    # the writer had written every chunk but the one it was filling (2 KiB)
    assert len(got) >= N_MESSAGES - 60


def test_bad_input_names_the_bag_and_changes_nothing(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(BagNotFoundError, match="nope' does not exist"):
        recover_bag(tmp_path / "nope")
    (tmp_path / "afile").write_text("x")
    with pytest.raises(BagNotFoundError, match="not a bag folder"):
        recover_bag(tmp_path / "afile")
    (tmp_path / "afile").unlink()
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(BagNotFoundError, match=r"empty_0\.mcap\.partial"):
        recover_bag(empty)
    garbage = tmp_path / "junk"
    garbage.mkdir()
    (garbage / "junk_0.mcap.partial").write_bytes(b"this is not an mcap file at all" * 10)
    with pytest.raises(BagFormatError, match="not an MCAP file"):
        recover_bag(garbage)
    assert [p.name for p in garbage.iterdir()] == ["junk_0.mcap.partial"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty", "junk"]
    done = tmp_path / "done"
    interrupted_bag(done)
    recover_bag(done)
    with pytest.raises(BagExistsError, match="nothing to recover"):
        recover_bag(done)
    # the command line: one error line, exit 2; a summary, exit 0
    assert main([str(garbage)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("bag_recover: error:") and "junk" in err
    assert "Traceback" not in err
    again = tmp_path / "again"
    interrupted_bag(again)
    assert main([str(again)]) == 0
    assert "recovered" in capsys.readouterr().out


def test_a_type_this_machine_does_not_know_is_kept_as_recorded(tmp_path: Path) -> None:
    from mcap.reader import make_reader

    folder = tmp_path / "custom"
    w = BagWriter(folder, chunk_size=1024, compression="none")
    w.open()
    w.add_topic("/lab/thing", "lab_msgs/msg/Thing", schema="int32 a\nfloat64 b\n",
                topic_type_hash="RIHS01_" + "0" * 64)
    for i in range(200):
        w.write("/lab/thing", struct.pack("<4xid", i, 0.5 * i), 10 + i)
    w.abort()
    recover_bag(folder)
    with BagReader(folder) as r:
        assert r.topics["/lab/thing"].msgtype == "lab_msgs/msg/Thing"
        assert r.topics["/lab/thing"].type_hash == "RIHS01_" + "0" * 64
        n = r.message_count
    assert n > 100
    with open(folder / "custom_0.mcap", "rb") as f:
        schema = next(iter(make_reader(f).get_summary().schemas.values()))  # type: ignore[union-attr]
    assert schema.name == "lab_msgs/msg/Thing"
    assert schema.data == b"int32 a\nfloat64 b\n"
