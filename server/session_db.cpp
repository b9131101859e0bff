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

// Schema version (PRAGMA user_version); bump when the table changes.
constexpr int kSchemaVersion = 1;

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS sessions (
  id               TEXT PRIMARY KEY,
  owner            TEXT NOT NULL,     -- hash of the creator's token; '' without tokens
  created_unix     REAL NOT NULL,
  mesh             BLOB NOT NULL,     -- the reference mesh (state_codec)
  options          BLOB NOT NULL,     -- AlignOptions (state_codec)
  window           INTEGER,           -- W; NULL: none
  window_closed    INTEGER NOT NULL,  -- W closed by a converged iteration
  committed_window INTEGER NOT NULL,  -- the window C came from; -1: the reference mesh
  commit_number    INTEGER NOT NULL,  -- C's commit number
  state            BLOB               -- C (state_codec); NULL: the reference state
);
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
    : dir_(dir), path_(dir + "/sessions.sqlite3") {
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
    exec("PRAGMA journal_mode = WAL");
    exec(sync_every_commit ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL");
    // The WAL file shrinks back after a checkpoint of a large state.
    exec("PRAGMA journal_size_limit = 67108864");
    exec("PRAGMA temp_store = MEMORY");
    Statement version(db_, "PRAGMA user_version", path_);
    const long found = version.step() ? version.column_int(0) : 0;
    if (found != 0 && found != kSchemaVersion) {
      throw StorageError(path_ + " has schema version " + std::to_string(found) +
                         ", this server knows version " + std::to_string(kSchemaVersion));
    }
    exec(kSchema);
    exec(("PRAGMA user_version = " + std::to_string(kSchemaVersion)).c_str());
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

void SessionDb::insert(const std::string& id, const std::string& owner, const Mesh& reference,
                       const AlignOptions& options, const WindowState& marks) {
  const std::string mesh = encode_mesh(reference), opts = encode_options(options);
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "INSERT INTO sessions (id, owner, created_unix, mesh, options, window, "
              "window_closed, committed_window, commit_number, state) "
              "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, NULL)",
              path_);
  s.text(1, id);
  s.text(2, owner);
  s.real(3, unix_now());
  s.blob(4, mesh);
  s.blob(5, opts);
  s.marks(6, marks);
  s.run();
}

void SessionDb::save_commit(const std::string& id, const WindowState& marks,
                            const AlignmentState* committed) {
  const std::string state = committed ? encode_state(*committed) : std::string();
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "UPDATE sessions SET window = ?2, window_closed = ?3, committed_window = ?4, "
              "commit_number = ?5, state = ?6 WHERE id = ?1",
              path_);
  s.text(1, id);
  s.marks(2, marks);
  committed ? s.blob(6, state) : s.null(6);
  s.run();
}

void SessionDb::save_window(const std::string& id, const WindowState& marks) {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "UPDATE sessions SET window = ?2, window_closed = ?3, committed_window = ?4, "
              "commit_number = ?5 WHERE id = ?1",
              path_);
  s.text(1, id);
  s.marks(2, marks);
  s.run();
}

void SessionDb::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  Statement s(db_, "DELETE FROM sessions WHERE id = ?1", path_);
  s.text(1, id);
  s.run();
}

void SessionDb::for_each(
    const std::function<void(StoredSession&&)>& restore,
    const std::function<void(const std::string& id, const std::string& why)>& skipped) {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "SELECT id, owner, mesh, options, window, window_closed, committed_window, "
              "commit_number, state FROM sessions ORDER BY created_unix, id",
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
      if (!s.column_null(8)) stored.committed = decode_state(s.column_blob(8));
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
