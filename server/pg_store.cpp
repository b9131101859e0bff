#include "pg_store.hpp"

#include <chrono>

#include "state_codec.hpp"

namespace ralign::server {

namespace {

// Schema version in ralign_schema; bump when a table changes.
constexpr int kSchemaVersion = 1;

// The tables of session_db.cpp with the lease in the sessions row. Large
// values are stored out of line, uncompressed (STORAGE EXTERNAL): doubles
// do not compress, and pglz would spend a commit's time trying.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS ralign_schema (version INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS ralign_sessions (
  id               TEXT PRIMARY KEY,
  owner            TEXT NOT NULL,              -- hash of the creator's token; '' without tokens
  created_unix     DOUBLE PRECISION NOT NULL,
  used_unix        DOUBLE PRECISION NOT NULL,  -- renewed by the replica serving it
  options          BYTEA NOT NULL,             -- AlignOptions (state_codec)
  window_number    BIGINT,                     -- W; NULL: none
  window_closed    BOOLEAN NOT NULL,           -- W closed by a converged iteration
  committed_window BIGINT NOT NULL,            -- the window C came from; -1: the reference mesh
  commit_number    BIGINT NOT NULL,            -- C's commit number
  holder           TEXT NOT NULL,              -- the replica that holds the lease
  epoch            BIGINT NOT NULL             -- the lease's fencing token: +1 every take-over
);
CREATE TABLE IF NOT EXISTS ralign_meshes (
  id   TEXT PRIMARY KEY REFERENCES ralign_sessions ON DELETE CASCADE,
  mesh BYTEA NOT NULL
);
CREATE TABLE IF NOT EXISTS ralign_states (
  id    TEXT PRIMARY KEY REFERENCES ralign_sessions ON DELETE CASCADE,  -- no row: the reference
  state BYTEA NOT NULL
);
CREATE TABLE IF NOT EXISTS ralign_state_changes (
  id     TEXT NOT NULL REFERENCES ralign_sessions ON DELETE CASCADE,
  seq    BIGINT NOT NULL,  -- applied in this order over ralign_states.state
  change BYTEA NOT NULL,
  PRIMARY KEY (id, seq)
);
ALTER TABLE ralign_meshes ALTER COLUMN mesh SET STORAGE EXTERNAL;
ALTER TABLE ralign_states ALTER COLUMN state SET STORAGE EXTERNAL;
ALTER TABLE ralign_state_changes ALTER COLUMN change SET STORAGE EXTERNAL;
)sql";

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

PgStore::PgStore(const std::string& url, std::string replica, bool sync_every_commit,
                 int connections)
    : where_(pg::redacted(url)),
      replica_(std::move(replica)),
      pool_(url, where_, connections,
            // normal: a commit is in PostgreSQL's WAL when the call returns,
            // which survives this server being killed and PostgreSQL being
            // restarted; full: also flushed to its disk (an fsync a commit).
            sync_every_commit ? "synchronous_commit=on" : "synchronous_commit=off") {
  auto c = pool_.get();
  pg::Transaction tx(*c);
  // One replica at a time; the tables made once only: their ALTERs take
  // locks that would wait for (and deadlock with) the other replicas' writes.
  c->run("SELECT pg_advisory_xact_lock(7290310)");
  pg::Result made = c->exec("SELECT to_regclass('ralign_schema') IS NOT NULL");
  if (!made.boolean(0, 0)) c->run(kSchema);
  pg::Result v = c->exec("SELECT max(version)::int8 FROM ralign_schema");
  const long found = v.rows() && !v.null(0, 0) ? v.integer(0, 0) : 0;
  if (found == 0) {
    c->exec("INSERT INTO ralign_schema (version) VALUES ($1)",
            pg::Params().integer(kSchemaVersion));
  } else if (found != kSchemaVersion) {
    throw StorageError(where_ + " has ralign schema version " + std::to_string(found) +
                       ", this server knows version " + std::to_string(kSchemaVersion));
  }
  tx.commit();
}

PgStore::Held PgStore::held(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto it = held_.find(id);
  return it == held_.end() ? Held{} : it->second;
}

long PgStore::epoch_of(const std::string& id) { return held(id).epoch; }

void PgStore::forget(const std::string& id) {
  std::lock_guard lock(mutex_);
  held_.erase(id);
}

void PgStore::insert(const std::string& id, const std::string& owner, const Mesh& reference,
                     const AlignOptions& options, const WindowState& marks) {
  const std::string mesh = encode_mesh(reference), opts = encode_options(options);
  const double now = unix_now();
  auto c = pool_.get();
  pg::Transaction tx(*c);
  pg::Params p;
  p.text(id).text(owner).real(now).bytes(opts);
  marks.window ? p.integer(*marks.window) : p.null_integer();
  p.boolean(marks.closed).integer(marks.committed_window).integer(marks.commit).text(replica_);
  const pg::Result r = c->exec(
      "INSERT INTO ralign_sessions (id, owner, created_unix, used_unix, options, window_number, "
      "window_closed, committed_window, commit_number, holder, epoch) "
      "VALUES ($1, $2, $3, $3, $4, $5, $6, $7, $8, $9, 1) ON CONFLICT (id) DO NOTHING",
      p);
  if (r.affected() == 0) throw SessionExists("session '" + id + "' exists in " + where_);
  c->exec("INSERT INTO ralign_meshes (id, mesh) VALUES ($1, $2)",
          pg::Params().text(id).bytes(mesh));
  tx.commit();
  std::lock_guard lock(mutex_);
  held_[id] = Held{1, StoredRecord{}};
}

namespace {

// The lease's UPDATE, $1 .. $7: a session's marks, written only while its
// epoch is the one this replica took. Every write below starts with it, in
// one statement with the rest, so that a write is one round trip and
// touches nothing once another replica took the session.
constexpr const char* kLease =
    "WITH lease AS (UPDATE ralign_sessions SET window_number = $3, window_closed = $4, "
    "committed_window = $5, commit_number = $6, used_unix = $7 WHERE id = $1 AND epoch = $2 "
    "RETURNING id)";

pg::Params lease_params(const std::string& id, long epoch, const WindowState& marks) {
  pg::Params p;
  p.text(id).integer(epoch);
  marks.window ? p.integer(*marks.window) : p.null_integer();
  p.boolean(marks.closed).integer(marks.committed_window).integer(marks.commit).real(unix_now());
  return p;
}

}  // namespace

bool PgStore::fenced(pg::Connection& c, const std::string& id, long epoch, const std::string& sql,
                     const pg::Params& params) {
  const pg::Result r = c.exec(sql.c_str(), params);
  if (r.rows() > 0 && r.integer(0, 0) > 0) return true;
  const pg::Result who =
      c.exec("SELECT holder, epoch FROM ralign_sessions WHERE id = $1", pg::Params().text(id));
  if (who.rows() == 0) return false;  // closed meanwhile
  throw LeaseLost("session " + id + " is held by replica " + who.text(0, 0) + " (epoch " +
                  std::to_string(who.integer(0, 1)) + "), not by " + replica_ + " (epoch " +
                  std::to_string(epoch) + "): nothing was written");
}

void PgStore::save_commit(const std::string& id, const WindowState& marks,
                          const AlignmentState* committed,
                          const std::vector<const StateChange*>& changes, long stored_commit) {
  const Held now = held(id);
  const CommitWrite write = encode_commit(now.record, committed, changes, stored_commit);
  pg::Params p = lease_params(id, now.epoch, marks);
  std::string sql = kLease;
  if (write.as_change) {
    sql +=
        ", put AS (INSERT INTO ralign_state_changes (id, seq, change) "
        "SELECT id, $8, $9 FROM lease)";
    p.integer(now.record.next_change).bytes(write.bytes);
  } else {
    sql += ", dropped AS (DELETE FROM ralign_state_changes c USING lease WHERE c.id = lease.id)";
    if (write.has_state) {
      sql +=
          ", put AS (INSERT INTO ralign_states (id, state) SELECT id, $8 FROM lease "
          "ON CONFLICT (id) DO UPDATE SET state = EXCLUDED.state)";
      p.bytes(write.bytes);
    } else {
      sql += ", gone AS (DELETE FROM ralign_states s USING lease WHERE s.id = lease.id)";
    }
  }
  sql += " SELECT count(*)::int8 FROM lease";
  auto c = pool_.get();
  if (!fenced(*c, id, now.epoch, sql, p)) return;
  std::lock_guard lock(mutex_);
  auto it = held_.find(id);
  if (it != held_.end() && it->second.epoch == now.epoch) {
    record_commit(it->second.record, write, marks.commit);
  }
}

void PgStore::save_window(const std::string& id, const WindowState& marks) {
  const long epoch = held(id).epoch;
  auto c = pool_.get();
  fenced(*c, id, epoch, std::string(kLease) + " SELECT count(*)::int8 FROM lease",
         lease_params(id, epoch, marks));
}

void PgStore::remove(const std::string& id) {
  const long epoch = held(id).epoch;
  auto c = pool_.get();
  const pg::Result r = c->exec("DELETE FROM ralign_sessions WHERE id = $1 AND epoch = $2",
                               pg::Params().text(id).integer(epoch));
  forget(id);
  if (r.affected() > 0) return;
  const pg::Result who =
      c->exec("SELECT holder FROM ralign_sessions WHERE id = $1", pg::Params().text(id));
  if (who.rows() > 0) {
    throw LeaseLost("session " + id + " is held by replica " + who.text(0, 0) +
                    ": not deleted by " + replica_);
  }
}

void PgStore::for_each(const std::function<void(StoredSession&&)>&,
                       const std::function<void(const std::string&, const std::string&)>&) {
  // Shared: each session is loaded by the replica it is called on (take_over).
}

std::optional<StoredSession> PgStore::take_over(const std::string& id) {
  auto c = pool_.get();
  pg::Transaction tx(*c);
  // The row's lock, held to the commit, orders this against the old
  // holder's writes: they either came before (and are read below) or find
  // the new epoch and touch nothing.
  const pg::Result row = c->exec(
      "UPDATE ralign_sessions SET holder = $2, epoch = epoch + 1, used_unix = $3 WHERE id = $1 "
      "RETURNING owner, options, window_number, window_closed, committed_window, commit_number, "
      "epoch",
      pg::Params().text(id).text(replica_).real(unix_now()));
  if (row.rows() == 0) return std::nullopt;
  const pg::Result mesh =
      c->exec("SELECT mesh FROM ralign_meshes WHERE id = $1", pg::Params().text(id));
  const pg::Result state =
      c->exec("SELECT state FROM ralign_states WHERE id = $1", pg::Params().text(id));
  const pg::Result changes =
      c->exec("SELECT seq, change FROM ralign_state_changes WHERE id = $1 ORDER BY seq",
              pg::Params().text(id));
  tx.commit();

  StoredSession s;
  s.id = id;
  s.owner = row.text(0, 0);
  s.options = decode_options(row.bytes(0, 1));
  if (!row.null(0, 2)) s.marks.window = row.integer(0, 2);
  s.marks.closed = row.boolean(0, 3);
  s.marks.committed_window = row.integer(0, 4);
  s.marks.commit = row.integer(0, 5);
  if (mesh.rows() == 0) throw CodecError("session " + id + " has no mesh");
  s.reference = decode_mesh(mesh.bytes(0, 0));
  Held h{row.integer(0, 6), StoredRecord{}};
  if (state.rows() > 0) {
    s.committed = decode_state(state.bytes(0, 0));
    h.record = StoredRecord{true, s.marks.commit, 0, state.bytes(0, 0).size(), 0};
  }
  for (int k = 0; k < changes.rows(); ++k) {
    if (!s.committed) throw CodecError("stored state changes over the reference state");
    apply_state_change(*s.committed, changes.bytes(k, 1));
    h.record.next_change = changes.integer(k, 0) + 1;
    h.record.change_bytes += changes.bytes(k, 1).size();
  }
  std::lock_guard lock(mutex_);
  held_[id] = h;
  return s;
}

bool PgStore::confirm(const std::string& id) {
  const long epoch = held(id).epoch;
  if (epoch == 0) return false;
  auto c = pool_.get();
  const pg::Result r =
      c->exec("SELECT epoch FROM ralign_sessions WHERE id = $1", pg::Params().text(id));
  return r.rows() > 0 && r.integer(0, 0) == epoch;
}

std::vector<std::string> PgStore::lost(const std::vector<std::string>& ids) {
  if (ids.empty()) return {};
  std::unordered_map<std::string, long> epochs;
  {
    auto c = pool_.get();
    const pg::Result r = c->exec("SELECT id, epoch FROM ralign_sessions WHERE id = ANY($1)",
                                 pg::Params().text_array(ids));
    for (int k = 0; k < r.rows(); ++k) epochs[r.text(k, 0)] = r.integer(k, 1);
  }
  std::vector<std::string> out;
  for (const auto& id : ids) {
    const auto it = epochs.find(id);
    if (it == epochs.end() || it->second != held(id).epoch) out.push_back(id);
  }
  return out;
}

std::vector<std::string> PgStore::renew(const std::vector<std::string>& used,
                                        double orphan_after_s) {
  auto c = pool_.get();
  const double now = unix_now();
  if (!used.empty()) {
    c->exec("UPDATE ralign_sessions SET used_unix = $3 WHERE id = ANY($1) AND holder = $2",
            pg::Params().text_array(used).text(replica_).real(now));
  }
  std::vector<std::string> orphans;
  if (orphan_after_s <= 0) return orphans;
  const pg::Result r = c->exec("DELETE FROM ralign_sessions WHERE used_unix < $1 RETURNING id",
                               pg::Params().real(now - orphan_after_s));
  for (int k = 0; k < r.rows(); ++k) orphans.push_back(r.text(k, 0));
  return orphans;
}

}  // namespace ralign::server
