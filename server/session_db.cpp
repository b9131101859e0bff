#include "session_db.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>

#include "state_codec.hpp"

namespace ralign::server {

namespace {

// Schema version (PRAGMA user_version); bump when a table changes.
// 2: the mesh and the state out of the sessions row, state_changes (a
// version 1 database is upgraded in place when opened: kUpgradeFrom1).
constexpr int kSchemaVersion = 2;

// The large values live in tables of their own: SQLite rewrites a whole
// row on every update, and the window marks change every step: with the
// mesh and the state in the sessions row, every step of a large session
// would rewrite its whole mesh and state.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS sessions (
  id               TEXT PRIMARY KEY,
  owner            TEXT NOT NULL,     -- hash of the creator's token; '' without tokens
  created_unix     REAL NOT NULL,
  options          BLOB NOT NULL,     -- AlignOptions (state_codec)
  window           INTEGER,           -- W; NULL: none
  window_closed    INTEGER NOT NULL,  -- W closed by a converged iteration
  committed_window INTEGER NOT NULL,  -- the window C came from; -1: the reference mesh
  commit_number    INTEGER NOT NULL   -- C's commit number
);
CREATE TABLE IF NOT EXISTS meshes (
  id   TEXT PRIMARY KEY,  -- the session
  mesh BLOB NOT NULL      -- its reference mesh (state_codec)
);
CREATE TABLE IF NOT EXISTS states (
  id    TEXT PRIMARY KEY,  -- the session; no row: C is the reference state
  state BLOB NOT NULL      -- C (state_codec), or the state its changes apply to
);
CREATE TABLE IF NOT EXISTS state_changes (
  id     TEXT NOT NULL,     -- the session
  seq    INTEGER NOT NULL,  -- applied in this order over states.state
  change BLOB NOT NULL,     -- state_codec's state change
  PRIMARY KEY (id, seq)
);
)sql";

// Version 1 kept the mesh and the state in the sessions row.
constexpr const char* kUpgradeFrom1 = R"sql(
INSERT INTO meshes (id, mesh) SELECT id, mesh FROM sessions;
INSERT INTO states (id, state) SELECT id, state FROM sessions WHERE state IS NOT NULL;
ALTER TABLE sessions DROP COLUMN mesh;
ALTER TABLE sessions DROP COLUMN state;
)sql";

// One prepared statement; throws StorageError naming the database.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path) {
    check(sqlite3_prepare_v2(db, sql, -1, &s_, nullptr), "prepare");
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void text(int i, const std::string& v) {
    check(sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_STATIC), "bind");
  }
  void blob(int i, const std::string& v) {
    check(sqlite3_bind_blob64(s_, i, v.data(), v.size(), SQLITE_STATIC), "bind");
  }
  void integer(int i, long v) { check(sqlite3_bind_int64(s_, i, v), "bind"); }
  void real(int i, double v) { check(sqlite3_bind_double(s_, i, v), "bind"); }
  void null(int i) { check(sqlite3_bind_null(s_, i), "bind"); }
  // Binds the marks at i .. i+3 (window, window_closed, committed_window, commit_number).
  void marks(int i, const WindowState& m) {
    m.window ? integer(i, *m.window) : null(i);
    integer(i + 1, m.closed);
    integer(i + 2, m.committed_window);
    integer(i + 3, m.commit);
  }

  // True while there is a row.
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) check(rc, "step");
    return false;
  }
  void run() {
    while (step()) {
    }
  }

  std::string column_text(int i) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s_, i));
    return p ? std::string(p, sqlite3_column_bytes(s_, i)) : std::string();
  }
  // Valid until the next step.
  std::string_view column_blob(int i) const {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(s_, i));
    return p ? std::string_view(p, sqlite3_column_bytes(s_, i)) : std::string_view();
  }
  long column_int(int i) const { return sqlite3_column_int64(s_, i); }
  bool column_null(int i) const { return sqlite3_column_type(s_, i) == SQLITE_NULL; }

 private:
  void check(int rc, const char* what) const {
    if (rc != SQLITE_OK) {
      throw StorageError(path_ + ": " + what + ": " + sqlite3_errmsg(db_));
    }
  }
  sqlite3* db_;
  const std::string& path_;
  sqlite3_stmt* s_ = nullptr;
};

// The directory's lock file, held exclusively; -1 never returned.
int lock_directory(const std::string& dir) {
  const std::string lock = dir + "/lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd < 0) throw StorageError("cannot open " + lock + ": " + std::strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd);
    throw StorageError(e == EWOULDBLOCK
                           ? "state directory " + dir + " is in use by another ralign-server"
                           : "cannot lock " + lock + ": " + std::strerror(e));
  }
  return fd;
}

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

SessionDb::SessionDb(const std::string& dir, bool sync_every_commit)
    : dir_(dir),
      path_(dir + "/sessions.sqlite3"),
      group_(mutex_, [this](const char* sql) { exec(sql); }) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw StorageError("cannot create the state directory " + dir + ": " + ec.message());
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all,
                               std::filesystem::perm_options::replace, ec);
  lock_fd_ = lock_directory(dir);
  const int rc =
      sqlite3_open_v2(path_.c_str(), &db_,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    ::close(lock_fd_);
    throw StorageError("cannot open " + path_ + ": " + why);
  }
  try {
    // Large pages for a new database (an existing one keeps its own): SQLite
    // writes a WAL frame a page, one pwrite each, and a NACA0012 commit is
    // some 20 pages of 4 KiB: 64 KiB pages cut the system calls of a commit
    // several times.
    exec("PRAGMA page_size = 65536");
    exec("PRAGMA journal_mode = WAL");
    exec(sync_every_commit ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL");
    // The WAL file shrinks back after a checkpoint of a large state.
    exec("PRAGMA journal_size_limit = 67108864");
    exec("PRAGMA temp_store = MEMORY");
    Statement version(db_, "PRAGMA user_version", path_);
    const long found = version.step() ? version.column_int(0) : 0;
    if (found != 0 && found != 1 && found != kSchemaVersion) {
      throw StorageError(path_ + " has schema version " + std::to_string(found) +
                         ", this server knows versions 1 and " + std::to_string(kSchemaVersion));
    }
    exec("BEGIN IMMEDIATE");
    try {
      exec(kSchema);
      if (found == 1) exec(kUpgradeFrom1);
      exec(("PRAGMA user_version = " + std::to_string(kSchemaVersion)).c_str());
      exec("COMMIT");
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  } catch (...) {
    sqlite3_close(db_);
    ::close(lock_fd_);
    throw;
  }
}

SessionDb::~SessionDb() {
  sqlite3_close(db_);
  ::close(lock_fd_);
}

void SessionDb::exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw StorageError(path_ + ": " + why);
  }
}

// BEGIN IMMEDIATE ... COMMIT, rolled back unless commit() is reached.
class SessionDb::Transaction {
 public:
  explicit Transaction(SessionDb& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (open_) sqlite3_exec(db_.db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    db_.exec("COMMIT");
    open_ = false;
  }

 private:
  SessionDb& db_;
  bool open_ = true;
};

void SessionDb::insert(const std::string& id, const std::string& owner, const Mesh& reference,
                       const AlignOptions& options, const WindowState& marks) {
  const std::string mesh = encode_mesh(reference), opts = encode_options(options);
  std::lock_guard lock(mutex_);
  Transaction tx(*this);
  Statement s(db_,
              "INSERT INTO sessions (id, owner, created_unix, options, window, window_closed, "
              "committed_window, commit_number) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
              path_);
  s.text(1, id);
  s.text(2, owner);
  s.real(3, unix_now());
  s.blob(4, opts);
  s.marks(5, marks);
  s.run();
  Statement m(db_, "INSERT INTO meshes (id, mesh) VALUES (?1, ?2)", path_);
  m.text(1, id);
  m.blob(2, mesh);
  m.run();
  tx.commit();
  stored_[id] = StoredRecord{};
}

void SessionDb::save_commit(const std::string& id, const WindowState& marks,
                            const AlignmentState* committed,
                            const std::vector<const StateChange*>& changes, long stored_commit) {
  StoredRecord now;
  {
    std::lock_guard lock(mutex_);
    now = stored_[id];
  }
  // Encoded outside the lock: other sessions' commits go on meanwhile (one
  // session's commits come one at a time, behind its own lock).
  const CommitWrite write = encode_commit(now, committed, changes, stored_commit);
  const bool saved = group_.run([&] {
    return write.as_change ? save_change(id, marks, write.bytes)
                           : save_whole(id, marks, write.has_state ? &write.bytes : nullptr);
  });
  if (saved) {
    std::lock_guard lock(mutex_);
    record_commit(stored_[id], write, marks.commit);
  }
}

bool SessionDb::update_marks(const std::string& id, const WindowState& marks) {
  Statement s(db_,
              "UPDATE sessions SET window = ?2, window_closed = ?3, committed_window = ?4, "
              "commit_number = ?5 WHERE id = ?1",
              path_);
  s.text(1, id);
  s.marks(2, marks);
  s.run();
  return sqlite3_changes(db_) > 0;
}

bool SessionDb::save_change(const std::string& id, const WindowState& marks,
                            const std::string& change) {
  if (!update_marks(id, marks)) return false;  // closed meanwhile: no orphan change
  Statement s(db_, "INSERT INTO state_changes (id, seq, change) VALUES (?1, ?2, ?3)", path_);
  s.text(1, id);
  s.integer(2, stored_[id].next_change);
  s.blob(3, change);
  s.run();
  return true;
}

bool SessionDb::save_whole(const std::string& id, const WindowState& marks,
                           const std::string* state) {
  if (!update_marks(id, marks)) return false;  // closed meanwhile
  for (const char* sql :
       {"DELETE FROM states WHERE id = ?1", "DELETE FROM state_changes WHERE id = ?1"}) {
    Statement drop(db_, sql, path_);
    drop.text(1, id);
    drop.run();
  }
  if (state) {
    Statement put(db_, "INSERT INTO states (id, state) VALUES (?1, ?2)", path_);
    put.text(1, id);
    put.blob(2, *state);
    put.run();
  }
  return true;
}

void SessionDb::save_window(const std::string& id, const WindowState& marks) {
  group_.run([&] { return update_marks(id, marks); });
}

void SessionDb::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  Transaction tx(*this);
  for (const char* sql :
       {"DELETE FROM sessions WHERE id = ?1", "DELETE FROM meshes WHERE id = ?1",
        "DELETE FROM states WHERE id = ?1", "DELETE FROM state_changes WHERE id = ?1"}) {
    Statement s(db_, sql, path_);
    s.text(1, id);
    s.run();
  }
  tx.commit();
  stored_.erase(id);
}

void SessionDb::for_each(
    const std::function<void(StoredSession&&)>& restore,
    const std::function<void(const std::string& id, const std::string& why)>& skipped) {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "SELECT s.id, s.owner, m.mesh, s.options, s.window, s.window_closed, "
              "s.committed_window, s.commit_number, t.state FROM sessions s "
              "LEFT JOIN meshes m ON m.id = s.id LEFT JOIN states t ON t.id = s.id "
              "ORDER BY s.created_unix, s.id",
              path_);
  while (s.step()) {
    StoredSession stored;
    stored.id = s.column_text(0);
    try {
      stored.owner = s.column_text(1);
      stored.reference = decode_mesh(s.column_blob(2));
      stored.options = decode_options(s.column_blob(3));
      if (!s.column_null(4)) stored.marks.window = s.column_int(4);
      stored.marks.closed = s.column_int(5) != 0;
      stored.marks.committed_window = s.column_int(6);
      stored.marks.commit = s.column_int(7);
      StoredRecord row;
      if (!s.column_null(8)) {
        stored.committed = decode_state(s.column_blob(8));
        row = StoredRecord{true, stored.marks.commit, 0, s.column_blob(8).size(), 0};
      }
      Statement changes(db_, "SELECT seq, change FROM state_changes WHERE id = ?1 ORDER BY seq",
                        path_);
      changes.text(1, stored.id);
      while (changes.step()) {
        if (!stored.committed) throw CodecError("stored state changes over the reference state");
        apply_state_change(*stored.committed, changes.column_blob(1));
        row.next_change = changes.column_int(0) + 1;
        row.change_bytes += changes.column_blob(1).size();
      }
      stored_[stored.id] = row;
    } catch (const CodecError& e) {
      skipped(stored.id, e.what());
      continue;
    }
    restore(std::move(stored));
  }
}

long SessionDb::count() {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT count(*) FROM sessions", path_);
  return s.step() ? s.column_int(0) : 0;
}

}  // namespace ralign::server
