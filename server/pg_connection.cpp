#include "pg_connection.hpp"

#include <endian.h>
#include <libpq-fe.h>

#include <cstring>

namespace ralign::server::pg {

namespace {

// Type oids of pg_type.
constexpr unsigned kBool = 16, kBytea = 17, kInt8 = 20, kText = 25, kFloat8 = 701,
                   kTextArray = 1009;

std::string be64(std::uint64_t v) {
  v = htobe64(v);
  return std::string(reinterpret_cast<const char*>(&v), 8);
}

// SQLSTATEs of a database that cannot serve now: connection failures (08),
// shutting down or starting up (57P01-57P03), too many connections (53300),
// a read-only standby (25006).
bool unavailable_state(const char* state) {
  if (!state) return false;
  return std::strncmp(state, "08", 2) == 0 || std::strncmp(state, "57P0", 4) == 0 ||
         std::strcmp(state, "53300") == 0 || std::strcmp(state, "25006") == 0;
}

std::string trimmed(const char* message) {
  std::string s = message ? message : "";
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

Params& Params::add(unsigned type, std::string value, bool binary, bool null) {
  types_.push_back(type);
  values_.push_back(std::move(value));
  formats_.push_back(binary ? 1 : 0);
  nulls_.push_back(null);
  return *this;
}

Params& Params::text(std::string v) { return add(kText, std::move(v), false); }
Params& Params::bytes(std::string_view v) { return add(kBytea, std::string(v), true); }
Params& Params::integer(long v) { return add(kInt8, be64(static_cast<std::uint64_t>(v)), true); }
Params& Params::real(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  return add(kFloat8, be64(bits), true);
}
Params& Params::boolean(bool v) { return add(kBool, std::string(1, v ? 1 : 0), true); }
Params& Params::null_integer() { return add(kInt8, {}, true, true); }
Params& Params::text_array(const std::vector<std::string>& v) {
  std::string a = "{";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) a += ',';
    a += '"';
    for (char ch : v[i]) {
      if (ch == '"' || ch == '\\') a += '\\';
      a += ch;
    }
    a += '"';
  }
  return add(kTextArray, a + "}", false);
}

Result::~Result() { PQclear(r_); }
int Result::rows() const { return PQntuples(r_); }
long Result::affected() const {
  const char* n = PQcmdTuples(r_);
  return n && *n ? std::stol(n) : 0;
}
bool Result::null(int row, int col) const { return PQgetisnull(r_, row, col); }
std::string_view Result::bytes(int row, int col) const {
  return {PQgetvalue(r_, row, col), static_cast<std::size_t>(PQgetlength(r_, row, col))};
}
long Result::integer(int row, int col) const {
  std::uint64_t v = 0;
  if (PQgetlength(r_, row, col) == 8) std::memcpy(&v, PQgetvalue(r_, row, col), 8);
  return static_cast<long>(be64toh(v));
}
bool Result::boolean(int row, int col) const {
  return PQgetlength(r_, row, col) == 1 && PQgetvalue(r_, row, col)[0] != 0;
}

Connection::Connection(const std::string& url, const std::string& where, const std::string& setting)
    : where_(where) {
  // Defaults first: the URL's own settings, expanded in place of dbname, win.
  // NOTICEs (a table that exists already) would go to stderr.
  const char* keys[] = {"connect_timeout", "application_name", "options", "dbname", nullptr};
  const std::string options =
      "-c client_min_messages=warning" + (setting.empty() ? "" : " -c " + setting);
  const char* values[] = {"3", "ralign-server", options.c_str(), url.c_str(), nullptr};
  c_ = PQconnectdbParams(keys, values, 1);
  if (PQstatus(c_) != CONNECTION_OK) {
    const std::string why = trimmed(PQerrorMessage(c_));
    PQfinish(c_);
    c_ = nullptr;
    throw StoreUnavailable("cannot connect to " + where_ + ": " + why);
  }
}

Connection::~Connection() { PQfinish(c_); }

bool Connection::healthy() const { return c_ && !broken_ && PQstatus(c_) == CONNECTION_OK; }

bool Connection::alive() {
  if (!healthy()) return false;
  if (PQconsumeInput(c_) == 0) broken_ = true;  // EOF or an error on the socket
  return healthy();
}

void Connection::fail(pg_result* r, const char* sql) {
  const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
  const bool down = PQstatus(c_) != CONNECTION_OK || unavailable_state(state) || !r;
  std::string why = trimmed(r ? PQresultErrorMessage(r) : PQerrorMessage(c_));
  if (why.empty()) why = trimmed(PQerrorMessage(c_));
  PQclear(r);
  std::string what(sql);
  what = what.substr(0, what.find_first_of(" \n"));  // the statement's verb is enough
  if (down) {
    broken_ = true;
    throw StoreUnavailable(where_ + " cannot be reached (" + what + "): " + why);
  }
  throw StorageError(where_ + ": " + what + ": " + why);
}

Result Connection::exec(const char* sql, const Params& p) {
  const int n = static_cast<int>(p.values_.size());
  std::vector<const char*> values(n);
  std::vector<int> lengths(n);
  for (int i = 0; i < n; ++i) {
    values[i] = p.nulls_[i] ? nullptr : p.values_[i].data();
    lengths[i] = static_cast<int>(p.values_[i].size());
  }
  pg_result* r = PQexecParams(c_, sql, n, p.types_.data(), values.data(), lengths.data(),
                              p.formats_.data(), 1);
  const ExecStatusType st = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (st != PGRES_TUPLES_OK && st != PGRES_COMMAND_OK) fail(r, sql);
  return Result(r);
}

void Connection::run(const char* sql) {
  pg_result* r = PQexec(c_, sql);
  const ExecStatusType st = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (st != PGRES_TUPLES_OK && st != PGRES_COMMAND_OK) fail(r, sql);
  PQclear(r);
}

Pool::Pool(std::string url, std::string where, int size, std::string setting)
    : url_(std::move(url)), where_(std::move(where)), size_(size), setting_(std::move(setting)) {}

Pool::~Pool() = default;

Pool::Lease::~Lease() { pool_.give_back(std::move(c_)); }

Pool::Lease Pool::get() {
  std::unique_lock lock(mutex_);
  freed_.wait(lock, [&] { return !idle_.empty() || out_ < size_; });
  ++out_;
  while (!idle_.empty()) {
    std::unique_ptr<Connection> c = std::move(idle_.back());
    idle_.pop_back();
    if (c->alive()) return Lease(*this, std::move(c));
  }
  lock.unlock();
  try {
    return Lease(*this, std::make_unique<Connection>(url_, where_, setting_));
  } catch (...) {
    lock.lock();
    --out_;
    freed_.notify_one();
    throw;
  }
}

void Pool::give_back(std::unique_ptr<Connection> c) {
  std::lock_guard lock(mutex_);
  --out_;
  if (c && c->healthy()) idle_.push_back(std::move(c));  // a broken one is made again
  freed_.notify_one();
}

Transaction::Transaction(Connection& c) : c_(c) { c_.run("BEGIN"); }

Transaction::~Transaction() {
  if (!open_ || !c_.healthy()) return;
  try {
    c_.run("ROLLBACK");
  } catch (...) {
    // The connection is marked broken and made again.
  }
}

void Transaction::commit() {
  c_.run("COMMIT");
  open_ = false;
}

std::string redacted(const std::string& url) {
  // postgresql://user:password@host/...: the password out.
  const auto scheme = url.find("://");
  if (scheme == std::string::npos) return url;
  const auto at = url.find('@', scheme);
  const auto colon = url.find(':', scheme + 3);
  if (at == std::string::npos || colon == std::string::npos || colon > at) return url;
  return url.substr(0, colon) + ":***" + url.substr(at);
}

}  // namespace ralign::server::pg
