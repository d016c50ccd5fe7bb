"""PersonStore: round trip, validation without partial writes, cap, migration, SIGKILL, bad files."""

import os
import signal
import sqlite3
import subprocess
import sys
import time

import numpy as np
import pytest

from iana_person_detection import person_store
from iana_person_detection.person_store import (InvalidInputError, PersonStore, StoreError,
                                                UnknownPersonError, inspect_file, migrate)

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src")


def vectors(seed, count):
    return np.random.default_rng(seed).normal(size=(count, 128)).astype(np.float32)


def test_round_trip_keeps_names_and_exact_float32_vectors(tmp_path):
    path = str(tmp_path / "sub" / "persons.db")
    store = PersonStore(path)
    alice = store.add_person("  Alice Müller ", vectors(1, 3))
    bob = store.add_person("Bob", vectors(2, 1))
    store.close()
    reopened = PersonStore(path)
    persons = reopened.all_persons()
    assert [(p.id, p.name) for p in persons] == [(alice.id, "Alice Müller"), (bob.id, "Bob")]
    np.testing.assert_array_equal(persons[0].vectors, vectors(1, 3))
    np.testing.assert_array_equal(persons[1].vectors, vectors(2, 1))
    assert reopened.schema_version == person_store.SCHEMA_VERSION


def test_database_uses_wal_foreign_keys_and_our_application_id(tmp_path):
    path = str(tmp_path / "persons.db")
    PersonStore(path).close()
    conn = sqlite3.connect(path)
    assert conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    assert conn.execute("PRAGMA application_id").fetchone()[0] == person_store.APPLICATION_ID
    fks = conn.execute("PRAGMA foreign_key_list(face_vectors)").fetchall()
    assert [(row[2], row[3], row[4]) for row in fks] == [("persons", "person_id", "id")]


def test_update_appends_and_drops_the_oldest_beyond_the_cap(tmp_path):
    store = PersonStore(str(tmp_path / "p.db"), max_vectors_per_person=5)
    person = store.add_person("Carol", vectors(3, 4))
    updated = store.update_person_features(person.id, vectors(4, 3))
    expected = np.vstack([vectors(3, 4), vectors(4, 3)])[-5:]
    np.testing.assert_array_equal(updated.vectors, expected)
    np.testing.assert_array_equal(store.get_person(person.id).vectors, expected)


def test_add_keeps_only_the_newest_vectors_beyond_the_cap(tmp_path):
    store = PersonStore(str(tmp_path / "p.db"), max_vectors_per_person=2)
    np.testing.assert_array_equal(store.add_person("Dan", vectors(5, 4)).vectors, vectors(5, 4)[-2:])


@pytest.mark.parametrize("name, rows", [
    ("", vectors(6, 1)), ("x" * 65, vectors(6, 1)), ("tab\tname", vectors(6, 1)),
    ("Eve", []), ("Eve", [np.zeros(127)]), ("Eve", [np.zeros(128), np.zeros(129)]),
    ("Eve", [np.full(128, np.nan)]),
])
def test_invalid_add_is_rejected_and_writes_nothing(tmp_path, name, rows):
    store = PersonStore(str(tmp_path / "p.db"))
    with pytest.raises(InvalidInputError):
        store.add_person(name, rows)
    assert store.all_persons() == []


def test_invalid_update_is_rejected_and_leaves_the_person_unchanged(tmp_path):
    store = PersonStore(str(tmp_path / "p.db"))
    person = store.add_person("Frank", vectors(7, 2))
    with pytest.raises(UnknownPersonError):
        store.update_person_features(person.id + 100, vectors(8, 1))
    with pytest.raises(InvalidInputError):
        store.update_person_features(person.id, [np.zeros(128), np.zeros(12)])
    np.testing.assert_array_equal(store.get_person(person.id).vectors, vectors(7, 2))
    assert len(store.all_persons()) == 1


def test_version_1_database_is_migrated_with_its_data(tmp_path):
    path = str(tmp_path / "old.db")
    conn = sqlite3.connect(path, isolation_level=None)
    assert migrate(conn, target=1) == 1
    conn.execute("INSERT INTO persons (name, created_at) VALUES ('Grace', 0)")
    conn.execute("INSERT INTO face_vectors (person_id, vector) VALUES (1, ?)", (vectors(9, 1)[0].tobytes(),))
    conn.close()
    store = PersonStore(path)
    assert store.schema_version == 2
    [grace] = store.all_persons()
    assert grace.name == "Grace"
    np.testing.assert_array_equal(grace.vectors, vectors(9, 1))
    columns = [row[1] for row in sqlite3.connect(path).execute("PRAGMA table_info(face_vectors)")]
    assert "added_at" in columns


def test_newer_schema_is_refused_and_left_untouched(tmp_path):
    path = str(tmp_path / "new.db")
    PersonStore(path).close()
    sqlite3.connect(path).execute("PRAGMA user_version = 99")
    before = open(path, "rb").read()
    with pytest.raises(StoreError):
        PersonStore(path)
    assert open(path, "rb").read() == before


def test_corrupt_file_is_moved_aside_and_reported(tmp_path):
    path = str(tmp_path / "persons.db")
    store = PersonStore(path)
    store.add_person("Heidi", vectors(10, 2))
    store.close()
    with open(path, "r+b") as handle:   # keep the header, destroy the pages behind it
        handle.seek(100)
        handle.write(os.urandom(8000))
    warnings = []
    fresh = PersonStore(path, log_warning=warnings.append)
    assert fresh.moved_aside_to and os.path.exists(fresh.moved_aside_to)
    assert warnings and fresh.moved_aside_to in warnings[0]
    assert fresh.all_persons() == []
    assert inspect_file(fresh.moved_aside_to) == "corrupt"


def test_foreign_files_are_moved_aside_not_overwritten(tmp_path):
    text = tmp_path / "a.db"
    text.write_text("not a database at all")
    other = tmp_path / "b.db"
    conn = sqlite3.connect(str(other))
    conn.execute("CREATE TABLE songs (title TEXT)")
    conn.commit()
    conn.close()
    for path, content in ((text, b"not a database at all"), (other, None)):
        store = PersonStore(str(path))
        assert store.moved_aside_to is not None
        if content is not None:
            assert open(store.moved_aside_to, "rb").read() == content
        else:
            tables = sqlite3.connect(store.moved_aside_to).execute("SELECT name FROM sqlite_master").fetchall()
            assert tables == [("songs",)]
        assert inspect_file(str(path)) == "ok"


WRITER = r"""
import sys, numpy as np
sys.path.insert(0, sys.argv[2])
from iana_person_detection.person_store import PersonStore
store = PersonStore(sys.argv[1], max_vectors_per_person=1000)
i = 0
while True:
    rows = np.full((4, 128), i, dtype=np.float32)
    person = store.add_person("p%d" % i, rows)
    print("add %d %d" % (person.id, i), flush=True)
    store.update_person_features(person.id, rows + 0.5)
    print("upd %d %d" % (person.id, i), flush=True)
    i += 1
"""


@pytest.mark.parametrize("run", range(3))
def test_sigkill_during_writes_loses_nothing_committed(tmp_path, run):
    path = str(tmp_path / "kill.db")
    proc = subprocess.Popen([sys.executable, "-c", WRITER, path, SRC], stdout=subprocess.PIPE, text=True)
    lines = []
    deadline = time.time() + 60
    while len(lines) < 20 + 7 * run and time.time() < deadline:
        lines.append(proc.stdout.readline().split())
    time.sleep(0.003 * run)   # land the kill at different points of a transaction
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    lines += [line.split() for line in proc.stdout.read().splitlines()]
    assert len(lines) >= 20
    store = PersonStore(path)
    assert store.moved_aside_to is None
    persons = {p.id: p for p in store.all_persons()}
    for kind, person_id, i in lines:
        person = persons[int(person_id)]
        assert person.name == "p%s" % i
        expected = [float(i)] * 4 + ([float(i) + 0.5] * 4 if kind == "upd" else [])
        if kind == "add":   # an update after the last printed line may also have committed
            assert len(person.vectors) in (4, 8)
        assert list(person.vectors[:len(expected), 0]) == expected
    for person in persons.values():   # nothing half-written: every transaction wrote 4 vectors
        assert len(person.vectors) in (4, 8)
