"""SQLite store of the people IANA knows and the face vectors it recognises them by.

One file, WAL journal, synchronous=FULL, every change in one transaction: a writer killed with
SIGKILL loses at most the transaction it had not committed. The file carries an application id
and a schema version (PRAGMA application_id / user_version); migrations bring older files up to
date, a file that is not ours or is damaged is moved aside (never overwritten) and reported.
"""

import os
import sqlite3
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence

import numpy as np

EMBEDDING_SIZE = 128
# 'IANA' in ASCII: tells our database apart from any other SQLite file at the same path.
APPLICATION_ID = 0x49414E41
NAME_MAX_LENGTH = 64
_VECTOR_BYTES = EMBEDDING_SIZE * 4
_SQLITE_HEADER = b"SQLite format 3\x00"

# Each entry brings the schema from version i to i + 1 (index 0: empty file -> version 1).
MIGRATIONS: List[Sequence[str]] = [
    (
        """CREATE TABLE persons (
               id INTEGER PRIMARY KEY AUTOINCREMENT,
               name TEXT NOT NULL CHECK (length(name) BETWEEN 1 AND 64),
               created_at REAL NOT NULL)""",
        """CREATE TABLE face_vectors (
               id INTEGER PRIMARY KEY AUTOINCREMENT,
               person_id INTEGER NOT NULL REFERENCES persons(id) ON DELETE CASCADE,
               vector BLOB NOT NULL CHECK (length(vector) = 512))""",
    ),
    (
        # Version 2: when a vector was learnt (to see how a person's face set evolves), and an
        # index so that trimming one person's vectors does not scan every vector.
        "ALTER TABLE face_vectors ADD COLUMN added_at REAL NOT NULL DEFAULT 0",
        "CREATE INDEX face_vectors_by_person ON face_vectors(person_id, id)",
    ),
]
SCHEMA_VERSION = len(MIGRATIONS)


class StoreError(RuntimeError):
    """The database cannot be used (e.g. written by a newer IANA)."""


class InvalidInputError(ValueError):
    """A request carried a bad name or vector; nothing was written."""


class UnknownPersonError(KeyError):
    """No person with the requested id exists; nothing was written."""


@dataclass
class PersonRecord:
    """A stored person; vectors is (n, 128) float32, oldest first."""

    id: int
    name: str
    vectors: np.ndarray


def validate_name(name) -> str:
    """Returns the stripped name or raises InvalidInputError (1..64 printable characters)."""
    if not isinstance(name, str):
        raise InvalidInputError("name must be a string")
    stripped = name.strip()
    if not 1 <= len(stripped) <= NAME_MAX_LENGTH:
        raise InvalidInputError("name must have 1..%d characters, got %d" % (NAME_MAX_LENGTH, len(stripped)))
    if not stripped.isprintable():
        raise InvalidInputError("name contains non-printable characters")
    return stripped


def validate_vectors(vectors) -> np.ndarray:
    """Returns the vectors as (n, 128) float32, or raises InvalidInputError (n >= 1, all finite)."""
    rows = list(vectors)
    if not rows:
        raise InvalidInputError("at least one face vector is required")
    for index, row in enumerate(rows):
        length = len(row)
        if length != EMBEDDING_SIZE:
            raise InvalidInputError(
                "face vector %d has %d components, expected %d" % (index, length, EMBEDDING_SIZE))
    array = np.asarray(rows, dtype=np.float32)
    if not np.all(np.isfinite(array)):
        raise InvalidInputError("face vectors contain NaN or infinite components")
    return array


def inspect_file(path: str) -> str:
    """Classifies an existing file: 'ok', 'empty', 'newer', 'foreign' or 'corrupt'."""
    if os.path.getsize(path) == 0:
        return "empty"
    with open(path, "rb") as handle:
        if handle.read(len(_SQLITE_HEADER)) != _SQLITE_HEADER:
            return "foreign"
    try:
        conn = sqlite3.connect(path, isolation_level=None)
        try:
            app_id = conn.execute("PRAGMA application_id").fetchone()[0]
            version = conn.execute("PRAGMA user_version").fetchone()[0]
            tables = conn.execute("SELECT count(*) FROM sqlite_master").fetchone()[0]
            check = conn.execute("PRAGMA quick_check").fetchone()[0]
        finally:
            conn.close()
    except sqlite3.DatabaseError:
        return "corrupt"
    if check != "ok":
        return "corrupt"
    if app_id == 0 and tables == 0:
        return "empty"
    if app_id != APPLICATION_ID:
        return "foreign"
    if version > SCHEMA_VERSION:
        return "newer"
    return "ok"


def migrate(conn: sqlite3.Connection, target: int = SCHEMA_VERSION) -> int:
    """Applies the missing migrations up to target in one transaction; returns the new version."""
    conn.execute("BEGIN IMMEDIATE")
    try:
        version = conn.execute("PRAGMA user_version").fetchone()[0]
        for step in range(version, target):
            for statement in MIGRATIONS[step]:
                conn.execute(statement)
        conn.execute("PRAGMA application_id = %d" % APPLICATION_ID)
        conn.execute("PRAGMA user_version = %d" % max(version, target))
        conn.execute("COMMIT")
    except BaseException:
        conn.execute("ROLLBACK")
        raise
    return max(version, target)


class PersonStore:
    """Persons and their face vectors in one SQLite file; safe to call from several threads."""

    def __init__(self, path: str, max_vectors_per_person: int = 30,
                 log_warning: Optional[Callable[[str], None]] = None):
        """Opens (creating or migrating) the database at path.

        Args:
            path: database file; its directory is created if missing.
            max_vectors_per_person: older vectors beyond this count are deleted on every write.
            log_warning: called with a message when a bad file was moved aside.
        Raises:
            StoreError: the file was written by a newer schema version.
        """
        if max_vectors_per_person < 1:
            raise ValueError("max_vectors_per_person must be >= 1")
        self.path = os.path.abspath(path)
        self.max_vectors_per_person = max_vectors_per_person
        self.moved_aside_to: Optional[str] = None
        self._lock = threading.Lock()
        directory = os.path.dirname(self.path)
        os.makedirs(directory, exist_ok=True)
        if os.path.exists(self.path):
            state = inspect_file(self.path)
            if state == "newer":
                raise StoreError("%s has a schema newer than %d; refusing to touch it"
                                 % (self.path, SCHEMA_VERSION))
            if state in ("foreign", "corrupt"):
                self.moved_aside_to = self._move_aside(state)
                if log_warning:
                    log_warning("%s is %s; moved it to %s and started an empty person database"
                                % (self.path, "not an IANA person database" if state == "foreign"
                                   else "damaged", self.moved_aside_to))
        self._conn = sqlite3.connect(self.path, isolation_level=None, check_same_thread=False)
        self._conn.execute("PRAGMA foreign_keys = ON")
        self._conn.execute("PRAGMA journal_mode = WAL")
        # FULL: a commit is on disk when it returns, also across power loss, not only process death.
        self._conn.execute("PRAGMA synchronous = FULL")
        self._conn.execute("PRAGMA busy_timeout = 5000")
        self.schema_version = migrate(self._conn)

    def _move_aside(self, reason: str) -> str:
        target = "%s.%s-%s" % (self.path, reason, time.strftime("%Y%m%dT%H%M%S"))
        suffix = 0
        while os.path.exists(target if suffix == 0 else "%s.%d" % (target, suffix)):
            suffix += 1
        if suffix:
            target = "%s.%d" % (target, suffix)
        # The journal files belong to the moved file; leaving them would corrupt the new database.
        for extension in ("-wal", "-shm"):
            if os.path.exists(self.path + extension):
                os.rename(self.path + extension, target + extension)
        os.rename(self.path, target)
        return target

    @contextmanager
    def _transaction(self):
        with self._lock:
            self._conn.execute("BEGIN IMMEDIATE")
            try:
                yield self._conn
                self._conn.execute("COMMIT")
            except BaseException:
                self._conn.execute("ROLLBACK")
                raise

    def close(self) -> None:
        """Closes the connection (checkpointing the WAL)."""
        with self._lock:
            self._conn.close()

    def all_persons(self) -> List[PersonRecord]:
        """Every stored person, ordered by id, with their vectors oldest first."""
        with self._lock:
            persons = self._conn.execute("SELECT id, name FROM persons ORDER BY id").fetchall()
            rows = self._conn.execute(
                "SELECT person_id, vector FROM face_vectors ORDER BY person_id, id").fetchall()
        grouped = {}
        for person_id, blob in rows:
            grouped.setdefault(person_id, []).append(np.frombuffer(blob, dtype="<f4"))
        return [PersonRecord(pid, name, _stack(grouped.get(pid, []))) for pid, name in persons]

    def get_person(self, person_id: int) -> PersonRecord:
        """The person with this id; raises UnknownPersonError."""
        with self._lock:
            return self._read_person(self._conn, person_id)

    def add_person(self, name: str, vectors) -> PersonRecord:
        """Stores a new person with their vectors (newest max_vectors_per_person kept).

        Raises:
            InvalidInputError: bad name or vectors (nothing written).
        """
        clean_name = validate_name(name)
        array = validate_vectors(vectors)[-self.max_vectors_per_person:]
        now = time.time()
        with self._transaction() as conn:
            cursor = conn.execute("INSERT INTO persons (name, created_at) VALUES (?, ?)", (clean_name, now))
            person_id = cursor.lastrowid
            self._insert_vectors(conn, person_id, array, now)
            return self._read_person(conn, person_id)

    def update_person_features(self, person_id: int, vectors) -> PersonRecord:
        """Appends vectors to a person and drops their oldest beyond max_vectors_per_person.

        Raises:
            InvalidInputError: bad vectors; UnknownPersonError: no such person (nothing written).
        """
        array = validate_vectors(vectors)
        with self._transaction() as conn:
            if conn.execute("SELECT 1 FROM persons WHERE id = ?", (int(person_id),)).fetchone() is None:
                raise UnknownPersonError(person_id)
            self._insert_vectors(conn, int(person_id), array, time.time())
            return self._read_person(conn, int(person_id))

    def _insert_vectors(self, conn, person_id: int, array: np.ndarray, now: float) -> None:
        conn.executemany(
            "INSERT INTO face_vectors (person_id, vector, added_at) VALUES (?, ?, ?)",
            [(person_id, row.astype("<f4").tobytes(), now) for row in array])
        conn.execute(
            """DELETE FROM face_vectors WHERE person_id = ? AND id NOT IN
                   (SELECT id FROM face_vectors WHERE person_id = ? ORDER BY id DESC LIMIT ?)""",
            (person_id, person_id, self.max_vectors_per_person))

    @staticmethod
    def _read_person(conn, person_id: int) -> PersonRecord:
        row = conn.execute("SELECT id, name FROM persons WHERE id = ?", (int(person_id),)).fetchone()
        if row is None:
            raise UnknownPersonError(person_id)
        blobs = conn.execute("SELECT vector FROM face_vectors WHERE person_id = ? ORDER BY id",
                             (int(person_id),)).fetchall()
        return PersonRecord(row[0], row[1], _stack([np.frombuffer(b[0], dtype="<f4") for b in blobs]))


def _stack(vectors) -> np.ndarray:
    if not vectors:
        return np.zeros((0, EMBEDDING_SIZE), dtype=np.float32)
    return np.vstack(vectors).astype(np.float32)


def default_database_path() -> str:
    """$ROS_HOME/iana/persons.db ($ROS_HOME defaults to ~/.ros, as in ROS itself)."""
    ros_home = os.environ.get("ROS_HOME") or os.path.join(os.path.expanduser("~"), ".ros")
    return os.path.join(ros_home, "iana", "persons.db")
